// The checks a PLY file passes before assimp reads it (LoadMesh, core/io/mesh.h).
#pragma once

#include <string>

namespace ppc {

// Assimp loops forever, aborts, reads out of bounds or allocates what a header claims on some
// truncated or malformed PLY files (several found by fuzz/ply_mesh), so before assimp sees a PLY:
// the header must be complete and well formed (known format, keywords and property types, counts
// that are non-negative integers up to kMaxPlyElements), a binary body must hold every element and
// list it declares, and an ASCII body is read line by line as assimp reads it (one instance per line,
// each value of its declared type, lists of their length, no control bytes).
// A .ply file that does not start with the line "ply" is refused. Non-PLY files pass through.
// IoError naming the file, the line and what is wrong.
void CheckPlyComplete(const std::string& path);

}  // namespace ppc
