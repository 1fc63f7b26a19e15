// File helpers: atomic writes (temporary name + rename) so no reader ever sees partial output.
#pragma once

#include <string>

namespace ppc {

// Writes `bytes` to `path` via `path.tmp.<pid>` and a rename; creates the parent directory.
void WriteFileAtomic(const std::string& path, const std::string& bytes);

// Reads a whole file; IoError naming the path if it cannot be read.
std::string ReadFile(const std::string& path);

// Creates `dir` and its parents if needed; IoError if that fails.
void EnsureDirectory(const std::string& dir);

// A temporary sibling path for `path` unique to this process: write there, then rename.
std::string TempPathFor(const std::string& path);

}  // namespace ppc
