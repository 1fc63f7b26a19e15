// Test support: a temporary directory removed at scope exit, and seeds keyed by test name.
#pragma once

#include <string>

#include "core/util/rng.h"

namespace ppc::testing {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// A generator seeded by the test's name (PoseLib style), so each test is reproducible on its own.
Rng SeededRng(const std::string& test_name);

// Repository root (PPC_SOURCE_DIR, set by ctest; falls back to the current directory).
std::string SourceDir();

}  // namespace ppc::testing
