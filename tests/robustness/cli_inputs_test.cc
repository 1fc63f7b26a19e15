// The robustness catalogue, part 3: command lines of the executables (spawned, as a user runs them):
// counts and seeds out of range, flags that contradict each other, directories and hostile files
// where a file is expected; each asserts the exit code and the key words on stderr.
#include <catch2/catch.hpp>
#include <filesystem>

#include "core/util/fs.h"
#include "tests/robustness/robustness_support.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

struct BadCommand {
  std::string name, exe, args;
  int exit_code;
  std::vector<std::string> words;  // on stderr
};

const char* kDatagen = "datagen/ppc_datagen";
const char* kTrain = "train/ppc_train";
const char* kEval = "eval/ppc_eval";

std::vector<BadCommand> Commands() {
  const std::string datagen = "--config datagen.yaml --dataset ds --obj 1 --out gen ";
  const std::string train = "--config train.yaml --dataset ds --shards gen --out run ";
  const std::string refine = "refine --dataset ds --split test --critics oracle --proposals p.csv --out r/out.csv ";
  const std::string score = "score --dataset ds --split test ";
  const std::string perturb = "perturb --dataset ds --split test ";
  const std::string sweep = "sweep --dataset ds --split test --frames 1:0:1 --out sw ";
  return {
      {"datagen.FramesZero",
       kDatagen,
       datagen + "--frames 0",
       2,
       {"usage error", "--frames", "0 is not an integer in [1,"}},
      {"datagen.NumShardsZero", kDatagen, datagen + "--num-shards 0", 2, {"--num-shards", "0 is not an integer"}},
      {"datagen.SeedNegative", kDatagen, datagen + "--seed -1", 2, {"--seed", "-1 is not a seed"}},
      {"datagen.SeedTooLarge", kDatagen, datagen + "--seed 18446744073709551616", 2, {"is not a seed"}},
      {"datagen.ShardIndexNegative", kDatagen, datagen + "--shard-index -3", 2, {"--shard-index", "-3"}},
      {"datagen.ObjZero", kDatagen, "--config datagen.yaml --dataset ds --obj 0 --out gen", 2, {"--obj", "0 is not"}},
      {"datagen.ConfigIsADirectory",
       kDatagen,
       "--config confdir --dataset ds --obj 1 --out gen",
       1,
       {"confdir is a directory"}},
      {"datagen.ConfigDuplicateKey",
       kDatagen,
       "--config dup.yaml --dataset ds --obj 1 --out gen",
       1,
       {"dup.yaml", "'output'", "twice", "line 1", "line 2"}},
      {"datagen.ConfigDuplicateNestedKey",
       kDatagen,
       "--config dup_key.yaml --dataset ds --obj 1 --out gen",
       1,
       {"dup_key.yaml", "'output.frames'", "line 2", "line 4"}},
      {"train.ObjZero", kTrain, train + "--obj 0", 2, {"--obj", "0 is not"}},
      {"train.ConfigDuplicateSection",
       kTrain,
       "--config dup_train.yaml --dataset ds --shards gen --out run --obj 1",
       1,
       {"dup_train.yaml", "'train'", "twice"}},
      {"perturb.SeedNegative", kEval, perturb + "--out p2.csv --seed -1", 2, {"--seed", "-1 is not a seed"}},
      {"perturb.UnknownObject", kEval, perturb + "--out p2.csv --obj 99", 1, {"99", "models_info.json"}},
      {"perturb.ObjectWithoutInstances",
       kEval,
       perturb + "--out p2.csv --obj 2",
       1,
       {"no ground-truth instance of object 2"}},
      {"perturb.OutIsADirectory", kEval, perturb + "--out outdir", 1, {"outdir is a directory"}},
      {"sweep.HugeRange", kEval, sweep + "--range-deg 1e9 --step-deg 1e-6", 2, {"sweep points", "larger step"}},
      {"sweep.BadFrame", kEval, "sweep --dataset ds --frames 1:0 --out sw", 2, {"scene:im:obj", "'1:0'"}},
      {"refine.BatchFramesZero", kEval, refine + "--batch-frames 0", 2, {"--batch-frames", "0 is not an integer"}},
      {"refine.OutDash",
       kEval,
       "refine --dataset ds --critics oracle --proposals p.csv --out -",
       2,
       {"needs a file name"}},
      {"refine.ConfigIsADirectory", kEval, refine + "--config confdir", 1, {"confdir is a directory"}},
      {"refine.FrameNotInSplit",
       kEval,
       "refine --dataset ds --split test --critics oracle --proposals missing_frame.csv "
       "--out r/out.csv",
       1,
       {"missing_frame.csv: line 3", "scene 1", "image 7", "no image 7"}},
      {"refine.ProposalsIsADirectory",
       kEval,
       "refine --dataset ds --critics oracle --proposals outdir --out r/o.csv",
       1,
       {"outdir is a directory"}},
      {"score.ResultsEmptyDirectory", kEval, score + "--results outdir", 1, {"outdir is a directory"}},
      {"score.HeaderWithEscapes", kEval, score + "--results esc.csv", 1, {"esc.csv", "line 1", "\\x1b[31m"}},
      {"score.TwoOutputsOnStdout", kEval, score + "--results p.csv --json - --instances -", 2, {"standard output"}},
      {"contact_sheet.ColsZero",
       "datagen/ppc_datagen_contact_sheet",
       "--shards gen --out s.png --cols 0",
       2,
       {"--cols", "0 is not"}},
  };
}

TEST_CASE("Robustness.CommandLines", "[robustness]") {
  testing::TempDir dir;
  testing::MakeTinyDataset(dir.File("ds"), 2);
  EnsureDirectory(dir.File("confdir"));
  EnsureDirectory(dir.File("outdir"));
  testing::WriteBytes(dir.File("datagen.yaml"), "output: {frames: 4}\n");
  testing::WriteBytes(dir.File("train.yaml"), "train: {epochs: 1}\n");
  testing::WriteBytes(dir.File("dup.yaml"), "output: {frames: 4}\noutput:\n  frames: 5\n");
  testing::WriteBytes(dir.File("dup_train.yaml"), "train: {epochs: 1}\ntrain: {lr: 0.1}\n");
  testing::WriteBytes(dir.File("dup_key.yaml"), "output:\n  frames: 4\n  frames_per_shard: 2\n  frames: 6\n");
  const std::string row = ",1,0.5,1 0 0 0 1 0 0 0 1,0 0 800,-1\n";
  const std::string header = "scene_id,im_id,obj_id,score,R,t,time\n";
  testing::WriteBytes(dir.File("p.csv"), header + "1,0" + row);
  testing::WriteBytes(dir.File("missing_frame.csv"), header + "1,0" + row + "1,7" + row);
  testing::WriteBytes(dir.File("esc.csv"), "\x1b[31mscene_id,im_id\n");
  int count = 0;
  for (const BadCommand& c : Commands()) {
    DYNAMIC_SECTION(c.name) {
      const testing::ExeRun r = testing::RunExe(c.exe, c.args, dir.path());
      INFO(c.exe << " " << c.args << "\nstderr: " << r.err);
      CHECK(r.exit_code == c.exit_code);
      for (const std::string& w : c.words) CHECK_THAT(r.err, Catch::Contains(w));
      CHECK(r.err.find('\x1b') == std::string::npos);  // nothing from a file reaches the terminal raw
      // No output and no temporary was left by the failed run.
      CHECK_FALSE(std::filesystem::exists(dir.File("p2.csv")));
      CHECK(std::filesystem::is_empty(dir.File("outdir")));
    }
    ++count;
  }
  CHECK(count >= 25);
}

TEST_CASE("Robustness.PerturbToStandardOutput", "[robustness]") {
  testing::TempDir dir;
  testing::MakeTinyDataset(dir.File("ds"), 2);
  const testing::ExeRun r = testing::RunExe(kEval, "perturb --dataset ds --split test --out - --seed 3", dir.path());
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.rfind("scene_id,im_id,obj_id,score,R,t,time\n1,0,1,", 0) == 0);  // the CSV alone
  CHECK_THAT(r.err, Catch::Contains("ppc_eval perturb: 2 proposals"));         // the summary on stderr
  CHECK_FALSE(std::filesystem::exists(dir.File("-")));
}

}  // namespace
}  // namespace ppc
