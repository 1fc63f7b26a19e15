// The shape families of the procedural objects (docs/objects.md lists them with their parameter
// ranges). Each builds its shape in a unit frame (largest extent ~1 to 2), centred on its symmetry
// centre with z as its main axis, and returns the symmetry candidates that its construction may have;
// the generator keeps those that the final coloured mesh really has (core/objects/symmetry.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geometry/rigid3.h"
#include "core/objects/mesh_builder.h"
#include "core/util/rng.h"

namespace ppc::objects {

struct Shape {
  MeshBuilder builder;
  nlohmann::json params;            // the drawn parameters, for objects.json
  std::vector<Rigid3d> candidates;  // discrete symmetry candidates about the origin
  int revolution_segments = 0;      // > 0: a surface of revolution about z with this many steps
  bool closed = true;               // geometrically closed (signed volume meaningful)
};

// Family names: superquadric, assembly, extrusion, lathe, blob, torus, frame, plate, vessel.
const std::vector<std::string>& FamilyNames();

// Builds one shape of `family` (one of FamilyNames()) from `rng`.
Shape BuildFamily(const std::string& family, Rng& rng);

// The families, one function each (families_solid.cc, families_parts.cc).
Shape BuildSuperquadric(Rng& rng);
Shape BuildExtrusion(Rng& rng);
Shape BuildLathe(Rng& rng);
Shape BuildBlob(Rng& rng);
Shape BuildAssembly(Rng& rng);
Shape BuildTorus(Rng& rng);
Shape BuildFrame(Rng& rng);
Shape BuildPlate(Rng& rng);
Shape BuildVessel(Rng& rng);

// Helpers shared by the families: exp(uniform(log lo, log hi)), and a smooth random radius profile
// r(t), t in [0, 1], through `knots` random values in [lo, hi] (Catmull-Rom, clamped to >= lo / 2).
double LogUniform(Rng& rng, double lo, double hi);
std::vector<double> RandomKnots(Rng& rng, int knots, double lo, double hi);
double SmoothProfile(const std::vector<double>& knots, double t);

}  // namespace ppc::objects
