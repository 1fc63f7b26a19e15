// The whole ppc_train pipeline on tiny data: a shard of Phong renders of a demo object, a few steps,
// resume equality, and the output files.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/geometry/so3.h"
#include "core/io/bop/dataset.h"
#include "core/io/mesh.h"
#include "core/io/shards/manifest.h"
#include "core/io/shards/shard_writer.h"
#include "core/model/checkpoint.h"
#include "core/render/renderer.h"
#include "core/util/fs.h"
#include "tests/support/temp_dir.h"
#include "train/trainer.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

const char kName[] = "TrainPipeline";

std::string DemoRoot() { return testing::SourceDir() + "/tools/demo_assets"; }

// Writes `n` Phong-shaded frames of object 1 at random poses into DIR/shard_00000.h5 + manifest.
void WriteTinyShard(const std::string& dir, int n) {
  BopDataset dataset(DemoRoot());
  Renderer renderer;
  renderer.AddMesh(LoadMesh(dataset.ModelPath(1)));
  const Intrinsics k{300, 300, 160, 120};
  const double diameter = dataset.object_info(1).diameter_mm;
  Rng rng = testing::SeededRng(kName);
  ShardWriter writer(dir + "/" + ShardFileName(0), ShardHeader{});
  for (int i = 0; i < n; ++i) {
    RenderRequest req;
    const Rigid3d pose(RandomRotation(rng), Eigen::Vector3d(Uniform(rng, -20, 20), Uniform(rng, -20, 20), 3.0 * diameter));
    req.items.push_back({0, pose, 1});
    req.k = k;
    req.width = 320;
    req.height = 240;
    req.shading = Shading::kPhong;
    req.want_instance = true;
    const RenderOutput out = renderer.Render(req);
    ShardSample s;
    s.rgb = out.rgb;
    s.mask = out.instance > 0;
    s.mask_visib = s.mask.clone();
    s.k = k;
    s.obj_id = 1;
    s.cam_from_model = pose;
    s.px_count_all = s.px_count_visib = cv::countNonZero(s.mask);
    writer.Add(s);
  }
  writer.Finish();
  AddToManifest(dir, {ShardFileName(0), 0, n, 1, "test", 0});
}

TrainOptions TinyOptions() {
  TrainOptions o;
  o.model.input_size = 64;
  o.model.width = 0.125;
  o.model.fc_hidden = 16;
  o.data.val_fraction = 0.25;
  o.data.val_samples = 6;
  o.data.workers = 2;
  o.train.epochs = 3;
  o.train.batches_per_epoch = 2;
  o.train.batch_size = 3;
  o.train.lr = 1e-3;
  o.train.lr_step_epochs = 2;
  o.train.device = "cpu";
  o.train.intra_op_threads = 1;
  return o;
}

TEST_CASE("TrainPipeline.RunsAndResumesToTheSameWeights", "[train]") {
  testing::TempDir dir;
  WriteTinyShard(dir.File("shards"), 12);
  TrainPaths paths;
  paths.dataset = DemoRoot();
  paths.obj_id = 1;
  paths.shards = dir.File("shards");
  paths.out = dir.File("straight");
  const TrainSummary straight = RunTraining(TinyOptions(), paths);
  CHECK(straight.completed);
  CHECK(straight.steps_done == 6);
  for (const char* f : {"resolved_config.yaml", "train_log.csv", "epochs.csv", "training_curves.png",
                        "summary.json", "critic.pt", "checkpoints/last.pt"})
    CHECK(std::filesystem::exists(paths.out + "/" + f));
  const auto summary = nlohmann::json::parse(ReadFile(paths.out + "/summary.json"));
  for (const char* key : {"val_mae_px", "val_spearman", "val_spearman_near", "samples_per_s", "data_wait_share"})
    CHECK(summary.contains(key));
  CHECK(summary["data_wait_share"].get<double>() >= 0.0);
  CHECK(summary["data_wait_share"].get<double>() <= 1.0);

  // Killed after one epoch, then resumed: the same final weights and the same log.
  TrainOptions first = TinyOptions();
  first.train.stop_after_epochs = 1;
  TrainPaths resumed = paths;
  resumed.out = dir.File("resumed");
  CHECK_FALSE(RunTraining(first, resumed).completed);
  CHECK_FALSE(std::filesystem::exists(resumed.out + "/critic.pt"));
  resumed.resume = true;
  CHECK(RunTraining(TinyOptions(), resumed).completed);
  Critic a = LoadCriticForInference(paths.out + "/critic.pt");
  Critic b = LoadCriticForInference(resumed.out + "/critic.pt");
  const auto pb = b->named_parameters();
  for (const auto& item : a->named_parameters()) {
    INFO(item.key());
    CHECK(torch::equal(item.value(), pb[item.key()]));
  }
  CHECK(ReadFile(paths.out + "/train_log.csv") == ReadFile(resumed.out + "/train_log.csv"));
}

TEST_CASE("TrainPipeline.MissingObjectInShards", "[train]") {
  testing::TempDir dir;
  WriteTinyShard(dir.File("shards"), 4);
  TrainPaths paths;
  paths.dataset = DemoRoot();
  paths.obj_id = 2;
  paths.shards = dir.File("shards");
  paths.out = dir.File("out");
  REQUIRE_THROWS_WITH(RunTraining(TinyOptions(), paths), Catch::Contains("no shard sample of object 2"));
}

}  // namespace
}  // namespace ppc
