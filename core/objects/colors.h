// Vertex-colour patterns of the procedural objects, from plain to richly textured. The renderer
// interpolates vertex colours over the faces, so a pattern is as fine as the tessellation.
// Patterns and what they depend on (which decides the symmetries an object can keep):
//   uniform   one colour                               (keeps every symmetry)
//   parts     one colour per part role                 (keeps the symmetries mapping roles onto roles)
//   bands     stripes across z, hard edges             (keeps rotations about z)
//   gradient  a smooth ramp along z                    (keeps rotations about z)
//   two_tone  two colours split by a random plane
//   stripes   stripes along a random direction
//   checker   a 3D checkerboard in a random frame
//   spots     discs of colour around random surface points on a base colour
//   noise     smooth random noise blending two or three colours
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/mesh.h"
#include "core/util/rng.h"

namespace ppc::objects {

// The pattern names above, in that order.
const std::vector<std::string>& PatternNames();

// Paints `mesh` (final size, mm) with a pattern drawn from `rng` (or `pattern` if not empty; it must
// be one of PatternNames()); `parts` is each vertex's part role. Colours are quantised to k / 255.
// Returns the pattern's record: {"pattern": name, ...its parameters}.
nlohmann::json PaintMesh(Rng& rng, const std::vector<int>& parts, const std::string& pattern, Mesh* mesh);

}  // namespace ppc::objects
