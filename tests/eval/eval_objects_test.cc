// Which critic ppc_eval uses for an object (eval/eval_objects.h): a folder of obj_XXXXXX/ critics,
// one critic for every object ('generic' or a checkpoint), and --fallback for the objects a folder
// has none for.
#include "eval/eval_objects.h"

#include <catch2/catch.hpp>
#include <cstdlib>

#include "core/util/errors.h"
#include "core/util/fs.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

TEST_CASE("EvalObjects.CriticOfEachObject", "[eval]") {
  testing::TempDir dir;
  EnsureDirectory(dir.File("critics/obj_000001"));
  WriteFileAtomic(dir.File("critics/obj_000001/critic.pt"), "x");
  WriteFileAtomic(dir.File("one.pt"), "x");
  const std::string critics = dir.File("critics");
  CHECK(CriticCheckpointFor(critics, "", 1) == dir.File("critics/obj_000001/critic.pt"));
  // An object without a critic is an error naming it, the folder and the way out ...
  REQUIRE_THROWS_AS(CriticCheckpointFor(critics, "", 2), IoError);
  REQUIRE_THROWS_WITH(CriticCheckpointFor(critics, "", 2), Catch::Contains("no critic for object 2") &&
                                                               Catch::Contains(critics) &&
                                                               Catch::Contains("--fallback generic"));
  // ... unless a fallback is given; objects that have their own keep it.
  CHECK(CriticCheckpointFor(critics, dir.File("one.pt"), 2) == dir.File("one.pt"));
  CHECK(CriticCheckpointFor(critics, dir.File("one.pt"), 1) == dir.File("critics/obj_000001/critic.pt"));
  // One checkpoint for every object.
  CHECK(CriticCheckpointFor(dir.File("one.pt"), "", 7) == dir.File("one.pt"));
  // 'generic': the shipped critic (here a PPC_CRITICS_DIR of the test's own).
  EnsureDirectory(dir.File("shipped/generic/checkpoints"));
  WriteFileAtomic(dir.File("shipped/generic/checkpoints/last.pt"), "x");
  setenv("PPC_CRITICS_DIR", dir.File("shipped").c_str(), 1);
  CHECK(CriticCheckpointFor("generic", "", 3) == dir.File("shipped/generic/checkpoints/last.pt"));
  CHECK(CriticCheckpointFor(critics, "generic", 3) == dir.File("shipped/generic/checkpoints/last.pt"));
  unsetenv("PPC_CRITICS_DIR");
  CHECK_THROWS_WITH(CriticCheckpointFor(dir.File("nowhere"), "", 1), Catch::Contains("neither 'oracle'"));
}

}  // namespace
}  // namespace ppc
