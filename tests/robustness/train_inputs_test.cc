// The robustness catalogue, part 4: the training and data-generation side. Shards that manifest.json
// lists but that cannot be used (ppc_train stops, the contact sheet warns), `--resume` without a
// checkpoint or with a changed config, and `--format bop` into a split made with another seed.
#include "core/model/checkpoint.h"  // first: libtorch brings glog's CHECK, catch.hpp replaces it

#include <catch2/catch.hpp>
#include <filesystem>

#include "core/io/bop/dataset.h"
#include "core/io/image.h"
#include "core/io/shards/manifest.h"
#include "core/io/shards/shard_writer.h"
#include "core/training/sample_sources.h"
#include "core/training/train_options.h"
#include "core/util/config.h"
#include "core/util/fs.h"
#include "core/util/logging.h"
#include "tests/robustness/robustness_support.h"
#include "tests/support/log_capture.h"
#include "tests/support/temp_dir.h"
#include "train/resume_check.h"

namespace ppc {
namespace {

using testing::BadInput;
using testing::WriteBytes;

// A complete shard of `n` samples of object `obj_id` (flat images: the lister reads metadata only).
void WriteTestShard(const std::string& path, int obj_id, int n) {
  ShardWriter writer(path, ShardHeader{});
  for (int i = 0; i < n; ++i) {
    ShardSample s;
    s.rgb = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 20, 30 + i));
    s.mask = s.mask_visib = cv::Mat(24, 32, CV_8UC1, cv::Scalar(255));
    s.k = Intrinsics{50, 50, 16, 12};
    s.obj_id = obj_id;
    writer.Add(s);
  }
  writer.Finish();
}

// An object folder with good shards 0 and 1 and shard 2 (listed) spoilt by `spoil`.
std::string ShardFolder(const std::string& root, const std::function<void(const std::string&)>& spoil) {
  const std::string dir = ShardDirForObject(root, 1);
  EnsureDirectory(dir);
  for (int s = 0; s < 3; ++s) {
    WriteTestShard(dir + "/" + ShardFileName(s), 1, 2);
    AddToManifest(dir, {ShardFileName(s), s, 2, 1, "h", 1});
  }
  spoil(dir + "/" + ShardFileName(2));
  return root;
}

std::vector<BadInput> ShardListCases(const std::string& d) {
  const auto listed = [d](const std::string& name, std::function<void(const std::string&)> spoil,
                          std::vector<std::string> words) {
    const std::string root = d + "/" + name;
    words.insert(words.begin(), "shard_00002.h5");
    return BadInput{"shards." + name, 1, words, [root, spoil] {
                      ShardFolder(root, spoil);
                      ShardSource source(root, 1, 0.0, 1.0, false);  // what ppc_train reads
                    }};
  };
  const auto cut = [](const std::string& p) { WriteBytes(p, ReadFile(p).substr(0, ReadFile(p).size() / 2)); };
  return {
      listed("Truncated", cut, {"cannot be used"}),
      listed("ZeroBytes", [](const std::string& p) { WriteBytes(p, ""); }, {"empty (0 bytes)"}),
      listed("RandomBytes", [](const std::string& p) { WriteBytes(p, std::string(5000, '\x42')); }, {"cannot be used"}),
      listed("Missing", [](const std::string& p) { std::filesystem::remove(p); }, {"the file is missing"}),
      listed("ForeignObject", [](const std::string& p) { WriteTestShard(p, 7, 2); }, {"object 7, not 1"}),
      listed("OtherCount", [](const std::string& p) { WriteTestShard(p, 1, 3); }, {"3 samples", "says 2"}),
      BadInput{"shards.ForeignManifestEntry",
               1,
               {"shard_00003.h5", "object 5", "foreign"},
               [d] {
                 ShardFolder(d + "/entry", [](const std::string&) {});
                 const std::string dir = ShardDirForObject(d + "/entry", 1);
                 WriteTestShard(dir + "/" + ShardFileName(3), 5, 2);
                 AddToManifest(dir, {ShardFileName(3), 3, 2, 5, "h", 1});
                 ShardSource source(d + "/entry", 1, 0.0, 1.0, false);
               }},
  };
}

// Real frames mixed into training (--real-split): checked before the first step.
std::vector<BadInput> RealFrameCases(const std::string& d) {
  const auto frames = [d](const std::string& name, const std::function<void(const std::string&)>& spoil,
                          std::vector<std::string> words) {
    return BadInput{"real_frames." + name, 1, words, [d, name, spoil] {
                      const std::string root = d + "/" + name;
                      testing::MakeTinyDataset(root, 2);
                      spoil(root + "/test/000001");
                      WriteBytes(root + "/list.txt", "1 0\n1 1\n");
                      const BopDataset dataset(root);
                      BopSource source(dataset, "test", root + "/list.txt", 1);
                    }};
  };
  return {
      frames("MaskVisibSmaller",
             [](const std::string& s) {
               WriteImage(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)), s + "/mask_visib/000001_000000.png");
             },
             {"000001_000000.png", "320 x 240", "expected 640 x 480", "rgb/000001.png"}),
      frames("RgbSmaller",
             [](const std::string& s) { WriteImage(cv::Mat(240, 320, CV_8UC3, cv::Scalar(0)), s + "/rgb/000000.png"); },
             {"rgb/000000.png", "320 x 240", "expected 640 x 480", "camera.json"}),
      frames("RgbTruncated",
             [](const std::string& s) {
               WriteBytes(s + "/rgb/000001.png", ReadFile(s + "/rgb/000001.png").substr(0, 100));
             },
             {"rgb/000001.png", "truncated PNG"}),
  };
}

TEST_CASE("Robustness.RealFramesForTraining", "[robustness]") {
  testing::TempDir dir;
  CHECK(testing::CheckCatalogue(RealFrameCases(dir.path())) >= 3);
}

TEST_CASE("Robustness.ShardsTrainingStops", "[robustness]") {
  testing::TempDir dir;
  CHECK(testing::CheckCatalogue(ShardListCases(dir.path())) >= 7);
}

TEST_CASE("Robustness.ShardsContactSheetWarns", "[robustness]") {
  testing::TempDir dir;
  ShardFolder(dir.path(), [](const std::string& p) { WriteBytes(p, ""); });
  const std::string folder = ShardDirForObject(dir.path(), 1);
  WriteTestShard(folder + "/" + ShardFileName(4), 1, 2);  // on disk, not listed
  testing::LogCapture warnings;
  const std::vector<std::string> shards = ListCompleteShards(folder, BadShards::kWarn);
  CHECK(shards.size() == 2);
  CHECK_THAT(warnings.text(),
             Catch::Contains("warning") && Catch::Contains("shard_00002.h5: skipped") && Catch::Contains("0 bytes"));
  CHECK_THAT(warnings.text(), Catch::Contains("shard_00004.h5 is not in manifest.json"));
}

std::string TrainYaml(double lr, int stop_after) {
  TrainOptions o;
  o.train.lr = lr;
  o.train.stop_after_epochs = stop_after;
  return YAML::Dump(OptionsToYaml(o));
}

TEST_CASE("Robustness.Resume", "[robustness]") {
  testing::TempDir dir;
  const std::string last = dir.File("checkpoints/last.pt");
  {
    testing::LogCapture warnings;
    CHECK_FALSE(CheckResume(last, TrainYaml(1e-3, 0), false));  // no checkpoint: from scratch, said so
    CHECK_THAT(warnings.text(), Catch::Contains("warning") && Catch::Contains("no checkpoint") &&
                                    Catch::Contains("training from scratch"));
  }
  CriticOptions small;
  small.input_size = 64, small.width = 0.125, small.fc_hidden = 8;
  Critic critic(small);
  SaveCheckpoint(last, critic, nullptr, CheckpointState{1, 2, "", TrainYaml(1e-3, 1), small.Patches(1.2, 512)});
  CHECK(CheckResume(last, TrainYaml(1e-3, 0), false));  // stop_after_epochs is run-only
  const std::vector<BadInput> cases = {
      {"resume.ChangedLr",
       1,
       {"last.pt", "train.lr: 0.001 -> 0.01", "--resume-changed-config"},
       [&] { CheckResume(last, TrainYaml(1e-2, 0), false); }},
      {"resume.TruncatedCheckpoint",
       1,
       {"truncated or corrupt checkpoint"},
       [&] {
         WriteBytes(dir.File("cut.pt"), ReadFile(last).substr(0, 500));
         CheckResume(dir.File("cut.pt"), TrainYaml(1e-3, 0), false);
       }},
  };
  CHECK(testing::CheckCatalogue(cases) == 2);
  testing::LogCapture warnings;
  CHECK(CheckResume(last, TrainYaml(1e-2, 0), true));  // --resume-changed-config
  CHECK_THAT(warnings.text(), Catch::Contains("train.lr: 0.001 -> 0.01"));
}

TEST_CASE("Robustness.BopSplitOfAnotherSeed", "[robustness]") {
  testing::TempDir dir;
  testing::MakeTinyDataset(dir.File("ds"), 1);
  WriteBytes(dir.File("bop.yaml"),
             "camera: {width: 96, height: 72, fx: 120, fy: 120, cx: 47.5, cy: 35.5}\n"
             "placement: {depth_min_mm: 500, depth_max_mm: 600}\n"
             "output: {frames: 2, frames_per_shard: 2, rgb_format: .png}\n");
  const std::string args = "--config bop.yaml --dataset ds --obj 1 --out synth/test --format bop ";
  const testing::ExeRun first = testing::RunExe("datagen/ppc_datagen", args + "--seed 1", dir.path());
  INFO("first: " << first.err);
  REQUIRE(first.exit_code == 0);
  const std::string image = ReadFile(dir.File("synth/test/000000/rgb/000000.png"));
  const std::string config = ReadFile(dir.File("synth/test/resolved_config.yaml"));
  const testing::ExeRun second = testing::RunExe("datagen/ppc_datagen", args + "--seed 2", dir.path());
  INFO("second: " << second.err);
  CHECK(second.exit_code == 1);
  CHECK_THAT(second.err, Catch::Contains("another configuration or seed") && Catch::Contains("run.yaml") &&
                             Catch::Contains("seed: 1 -> 2"));
  CHECK(ReadFile(dir.File("synth/test/000000/rgb/000000.png")) == image);  // left as it was
  CHECK(ReadFile(dir.File("synth/test/resolved_config.yaml")) == config);  // and still describes it
  const testing::ExeRun again = testing::RunExe("datagen/ppc_datagen", args + "--seed 1", dir.path());
  CHECK(again.exit_code == 0);  // the same seed: finished, skipped
  CHECK_THAT(again.out, Catch::Contains("1 already finished"));
}

}  // namespace
}  // namespace ppc
