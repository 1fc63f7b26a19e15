// Test support for ppc_datagen: a tiny BOP model set of convex meshes made by the test itself
// (never the demo objects), a config writer and a runner of the ppc_datagen executable.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace ppc::testing {

// Writes <root>/models/obj_00000{1,2,3}.ply (a box, a sphere, a 12-sided prism; convex, coloured,
// ~80-110 mm) and models_info.json.
void WriteConvexModelSet(const std::string& root);

// Writes a datagen YAML: `extra` lines are appended verbatim (later keys of a section must not repeat).
std::string WriteConfig(const std::string& path, const std::string& yaml);

// Runs build/datagen/ppc_datagen with `args` (and optional environment prefix); returns the exit code.
int RunDatagenExe(const std::string& args, const std::string& env = "");

// Every regular file under `dir` (relative path -> bytes), for byte comparisons.
std::map<std::string, std::string> ReadTree(const std::string& dir);

}  // namespace ppc::testing
