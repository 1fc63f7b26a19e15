// One critic over a pool of objects (ppc_train --objects / --val-objects, issue 13): each sample's
// object comes from its online frame, validation observes only the held-out objects, and the
// pool's rules are enforced with clear errors.
#include <filesystem>
#include <set>

#include "core/objects/generator.h"
#include "core/training/training_data.h"
#include "core/util/errors.h"
#include "tests/support/temp_dir.h"
#include "train/trainer.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

// Six procedural objects in DIR/models and a datagen YAML for their online frames.
TrainPaths PoolRun(testing::TempDir& dir) {
  objects::ObjectSetOptions o;
  o.count = 6;
  o.seed = 11;
  o.min_diameter_mm = 60;
  o.max_diameter_mm = 200;
  objects::WriteObjectSet(o, dir.path());
  TrainPaths paths;
  paths.dataset = dir.path();
  paths.objects = "1-4";
  paths.val_objects = "5,6";
  paths.out = dir.File("run");
  return paths;
}

TrainOptions PoolOptions() {
  TrainOptions o;
  o.model.input_size = 64;
  o.model.width = 0.125;
  o.model.fc_hidden = 16;
  o.data.val_samples = 8;
  o.data.workers = 1;
  o.data.online_share = 1.0;
  o.data.online_frames_per_batch = 2;
  o.data.online_datagen_config = testing::SourceDir() + "/configs/datagen/generic.yaml";
  o.train.epochs = 2;
  o.train.batches_per_epoch = 2;
  o.train.batch_size = 4;
  o.train.lr = 1e-3;
  o.train.device = DeviceChoice::kCpu;
  o.train.intra_op_threads = 1;
  return o;
}

TEST_CASE("TrainPool.SamplesComeFromTheTrainingObjectsValidationFromTheOthers", "[train]") {
  testing::TempDir dir;
  const TrainPaths paths = PoolRun(dir);
  const TrainingData data(PoolOptions(), paths);
  REQUIRE(data.is_pool());
  REQUIRE(data.objects().size() == 6u);
  CHECK(data.object_ids() == std::vector<int>{1, 2, 3, 4, 5, 6});
  CHECK(data.Describe() == "a pool of 4 training objects (ids 1-4), validation on 2 others");
  // Samples carry their object through its mesh id (= index into objects()).
  auto worker = data.MakeWorker();
  std::set<int> trained;
  for (int b = 0; b < 6; ++b)
    for (const TrainingSample& s : data.TrainBatch(*worker, 0, b)) trained.insert(s.object);
  CHECK(trained.size() >= 2u);
  for (int id : trained) CHECK(id < 4);  // objects 1-4 only
  std::set<int> validated;
  for (const auto& batch : data.ValidationBatches(4))
    for (const TrainingSample& s : batch) validated.insert(s.object);
  CHECK(validated == std::set<int>{4, 5});  // objects 5 and 6
  // The same (epoch, batch) gives the same samples; a rank's share is the slice of the batch.
  auto again = data.MakeWorker();
  const auto whole = data.TrainBatch(*again, 1, 3);
  const auto tail = data.TrainBatch(*again, 1, 3, 2, 4);
  REQUIRE(tail.size() == 2u);
  CHECK(tail[0].target_px == whole[2].target_px);
  CHECK(tail[1].object == whole[3].object);
}

TEST_CASE("TrainPool.TrainsAndStops", "[train]") {
  testing::TempDir dir;
  const TrainPaths paths = PoolRun(dir);
  const TrainSummary s = RunTraining(PoolOptions(), paths);
  CHECK(s.completed);
  CHECK(s.steps_done == 4);
  CHECK(std::filesystem::exists(paths.out + "/critic.pt"));
  CHECK(SummaryLine(s, "pool 1-4").rfind("ppc_train pool 1-4: 2 epochs (complete)", 0) == 0);
  // --validate of the finished critic scores the run's own validation samples (online frames of the
  // held-out objects) with the same weights: the figures of its last epoch.
  TrainPaths check = paths;
  check.out = dir.File("validate");
  const Validation v = ValidateCritic(PoolOptions(), check, paths.out);
  CHECK(v.metrics.count == 8);
  CHECK(v.metrics.spearman == Approx(s.val_spearman).margin(1e-4));
  CHECK(v.metrics.mae_px == Approx(s.val_mae_px).epsilon(1e-4));
  CHECK(std::filesystem::exists(check.out + "/validation.json"));
}

TEST_CASE("TrainPool.RulesAreEnforced", "[train]") {
  testing::TempDir dir;
  TrainPaths paths = PoolRun(dir);
  paths.val_objects = "4-6";
  CHECK_THROWS_WITH(TrainingData(PoolOptions(), paths), Catch::Contains("object 4 is in both"));
  paths.val_objects = "";
  CHECK_THROWS_WITH(TrainingData(PoolOptions(), paths), Catch::Contains("--objects needs --val-objects"));
  paths.val_objects = "7";
  CHECK_THROWS_WITH(TrainingData(PoolOptions(), paths), Catch::Contains("7"));
  paths.val_objects = "5";
  TrainOptions o = PoolOptions();
  o.data.online_share = 0.5;
  CHECK_THROWS_WITH(TrainingData(o, paths), Catch::Contains("data.online_share = 1"));
  paths.shards = dir.File("shards");
  CHECK_THROWS_WITH(TrainingData(PoolOptions(), paths), Catch::Contains("drop --shards"));
}

}  // namespace
}  // namespace ppc
