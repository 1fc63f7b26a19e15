// Measurements of a mesh for models_info.json and for the checks of the generated objects.
#pragma once

#include <Eigen/Core>

#include "core/io/mesh.h"

namespace ppc::objects {

// Mesh::ComputeDiameter's value (the same vertex pairs, the same float arithmetic, so bit for bit
// equal), found without visiting every pair: pairs that cannot beat the best so far (by their
// distances to the centroid) are skipped. mm.
double FastDiameter(const Mesh& mesh);

// Signed volume enclosed by the faces (positive when a closed mesh is wound counter-clockwise seen
// from outside); mm^3. Meaningful for geometrically closed meshes.
double SignedVolume(const Mesh& mesh);

// Axis-aligned bounding box of the vertices: min corner and extents (max - min), mm.
void BoundingBox(const Mesh& mesh, Eigen::Vector3d* min_mm, Eigen::Vector3d* size_mm);

}  // namespace ppc::objects
