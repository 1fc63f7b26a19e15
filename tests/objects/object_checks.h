// Independent checks of generated meshes for the core/objects tests: a brute-force-by-sweep vertex
// matcher (not the generator's hash grid) and face/normal consistency.
#pragma once

#include <string>

#include "core/geometry/rigid3.h"
#include "core/io/mesh.h"

namespace ppc::testing {

// For each vertex v: is there a vertex within tol_mm of S v with the same colour (exactly) and a
// normal within acos(0.99) of S n? Returns the number of vertices without one, and in *max_nearest
// the largest nearest-vertex distance (any colour).
int UnmatchedUnder(const Mesh& mesh, const Rigid3d& s, double tol_mm, double* max_nearest);

// Problems of a mesh as a string ("" if none): a face index out of range, a non-unit normal, a vertex
// normal pointing against its faces (dot with the area-weighted face normal <= 0).
std::string MeshProblems(const Mesh& mesh);

}  // namespace ppc::testing
