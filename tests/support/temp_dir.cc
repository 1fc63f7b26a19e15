#include "tests/support/temp_dir.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace ppc::testing {

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "ppc_test_XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

Rng SeededRng(const std::string& test_name) { return Rng(HashString(test_name)); }

std::string SourceDir() {
  const char* dir = std::getenv("PPC_SOURCE_DIR");
  return dir ? dir : ".";
}

}  // namespace ppc::testing
