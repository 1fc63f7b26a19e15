// Where critics are found (core/model/critic_files.h): run folders, checkpoint files and the shipped
// critics under PPC_CRITICS_DIR.
#include "core/model/critic_files.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/support/log_capture.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

// Sets an environment variable for the scope of a test.
struct ScopedEnv {
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    const char* old = std::getenv(name);
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() { had_ ? setenv(name_, old_.c_str(), 1) : unsetenv(name_); }
  const char* name_;
  bool had_ = false;
  std::string old_;
};

TEST_CASE("CriticFiles.GenericIsTheShippedCriticOrItsLastCheckpoint", "[model]") {
  testing::TempDir dir;
  ScopedEnv env("PPC_CRITICS_DIR", dir.path());
  CHECK(ShippedCriticsDir() == dir.path());
  // Nothing there yet: the error says where it looked and how to make it.
  REQUIRE_THROWS_AS(ResolveCriticCheckpoint("generic"), IoError);
  REQUIRE_THROWS_WITH(ResolveCriticCheckpoint("generic"),
                      Catch::Contains(dir.File("generic")) && Catch::Contains("tools/pretrain_generic.sh"));
  // A pretraining stopped between sessions: its last.pt.
  EnsureDirectory(dir.File("generic/checkpoints"));
  WriteFileAtomic(dir.File("generic/checkpoints/last.pt"), "x");
  CHECK(ResolveCriticCheckpoint("generic") == dir.File("generic/checkpoints/last.pt"));
  // A finished one: its critic.pt.
  WriteFileAtomic(dir.File("generic/critic.pt"), "x");
  CHECK(ResolveCriticCheckpoint("generic") == dir.File("generic/critic.pt"));
}

TEST_CASE("CriticFiles.FilesAndRunFolders", "[model]") {
  testing::TempDir dir;
  WriteFileAtomic(dir.File("a.pt"), "x");
  CHECK(ResolveCriticCheckpoint(dir.File("a.pt")) == dir.File("a.pt"));
  EnsureDirectory(dir.File("run/checkpoints"));
  WriteFileAtomic(dir.File("run/checkpoints/epoch_0002.pt"), "x");
  WriteFileAtomic(dir.File("run/checkpoints/epoch_0010.pt"), "x");
  {  // a run stopped before its schedule's end: its latest state, and a warning that says so
    testing::LogCapture warnings;
    CHECK(ResolveCriticCheckpoint(dir.File("run")) == dir.File("run/checkpoints/epoch_0010.pt"));
    CHECK_THAT(warnings.text(), Catch::Contains("warning") && Catch::Contains("has no critic.pt") &&
                                    Catch::Contains("did not finish") && Catch::Contains("epoch_0010.pt"));
  }
  WriteFileAtomic(dir.File("run/critic.pt"), "x");
  {  // finished: its critic.pt, nothing to warn about
    testing::LogCapture warnings;
    CHECK(ResolveCriticCheckpoint(dir.File("run")) == dir.File("run/critic.pt"));
    CHECK(warnings.text().find("warning") == std::string::npos);
  }
  EnsureDirectory(dir.File("empty"));
  CHECK_THROWS_WITH(ResolveCriticCheckpoint(dir.File("empty")), Catch::Contains("no critic checkpoint"));
  CHECK_THROWS_WITH(ResolveCriticCheckpoint(dir.File("nothing")),
                    Catch::Contains("nothing") && Catch::Contains("neither 'generic'"));
}

}  // namespace
}  // namespace ppc
