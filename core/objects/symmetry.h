// Symmetries of the generated objects: candidate rotations from the construction and the check that
// keeps only those the tessellated, coloured mesh really has. BOP's convention (models_info.json):
// a symmetry S is a model_from_model transform with S(mesh) = mesh, geometry and colour alike.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/rigid3.h"
#include "core/io/mesh.h"

namespace ppc::objects {

// The 23 rotations other than the identity that map the coordinate axes onto themselves (the
// rotation group of the cube), about the origin.
std::vector<Rigid3d> AxisRotations();

// The dihedral group D_n about z, less the identity: rotations by 2 pi k / n about z (k = 1..n-1)
// and the half turns about the n axes in the xy plane at angles pi k / n from +x.
std::vector<Rigid3d> DihedralRotations(int n);

// How well `s` maps the mesh onto itself: each transformed vertex needs a vertex within `tol_mm`
// with the same colour and a normal within ~8 degrees of the transformed normal.
struct SymmetryCheck {
  int unmatched = 0;           // vertices without such a partner
  double max_distance_mm = 0;  // largest distance from a transformed vertex to its nearest vertex
};
SymmetryCheck CheckSymmetry(const Mesh& mesh, const Rigid3d& s, double tol_mm);

// The candidates that map the mesh onto itself (CheckSymmetry with no unmatched vertex), duplicates
// (within 1e-9) removed, in candidate order.
std::vector<Rigid3d> KeepSymmetries(const Mesh& mesh, const std::vector<Rigid3d>& candidates, double tol_mm);

// True if `s` is a rotation about the z axis through the origin (other than the identity).
bool IsRotationAboutZ(const Rigid3d& s);

}  // namespace ppc::objects
