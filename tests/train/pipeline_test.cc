// The whole ppc_train pipeline on tiny data: a shard of Phong renders of a demo object, a few steps,
// resume equality, and the output files.
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/geometry/so3.h"
#include "core/geometry/zoom_in.h"
#include "core/io/bop/dataset.h"
#include "core/io/mesh.h"
#include "core/io/shards/manifest.h"
#include "core/io/shards/shard_writer.h"
#include "core/model/checkpoint.h"
#include "core/render/renderer.h"
#include "core/synth/datagen_options.h"
#include "core/training/train_loop.h"
#include "core/training/training_data.h"
#include "core/training/val_metrics.h"
#include "core/util/config.h"
#include "core/util/fs.h"
#include "tests/support/log_capture.h"
#include "tests/support/temp_dir.h"
#include "tests/support/tinted_frame.h"
#include "train/distributed.h"
#include "train/resume_check.h"
#include "train/stop_signal.h"
#include "train/trainer.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

const char kName[] = "TrainPipeline";

std::string DemoRoot() { return testing::SourceDir() + "/tools/demo_assets"; }

// Demo object `obj_id` added to `renderer`, with its diameter and 300 of its vertices.
SampleObject DemoSampleObject(int obj_id, Renderer& renderer) {
  BopDataset dataset(DemoRoot());
  const Mesh mesh = LoadMesh(dataset.ModelPath(obj_id));
  SampleObject object;
  object.mesh_id = renderer.AddMesh(mesh);
  object.diameter_mm = dataset.object_info(obj_id).diameter_mm;
  object.points_in_model = SubsampleVertices(mesh.vertices, 300);
  return object;
}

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
    const Rigid3d pose(RandomRotation(rng),
                       Eigen::Vector3d(Uniform(rng, -20, 20), Uniform(rng, -20, 20), 3.0 * diameter));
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
  o.train.device = DeviceChoice::kCpu;
  o.train.intra_op_threads = 1;
  return o;
}

// A tiny shard of `frames` object-1 frames in DIR/shards and the paths of a run on object `obj_id`.
TrainPaths TinyRun(testing::TempDir& dir, int frames, int obj_id) {
  WriteTinyShard(dir.File("shards"), frames);
  TrainPaths paths;
  paths.dataset = DemoRoot();
  paths.obj_id = obj_id;
  paths.shards = dir.File("shards");
  return paths;
}

TEST_CASE("TrainPipeline.RunsAndResumesToTheSameWeights", "[train]") {
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 12, 1);
  paths.out = dir.File("straight");
  const TrainSummary straight = RunTraining(TinyOptions(), paths);
  CHECK(straight.completed);
  CHECK(straight.steps_done == 6);
  for (const char* f : {"resolved_config.yaml", "train_log.csv", "epochs.csv", "training_curves.png", "summary.json",
                        "critic.pt", "checkpoints/last.pt"})
    CHECK(std::filesystem::exists(paths.out + "/" + f));
  const auto summary = nlohmann::json::parse(ReadFile(paths.out + "/summary.json"));
  for (const char* key : {"val_mae_px", "val_spearman", "val_spearman_near", "samples_per_s", "data_wait_share"})
    CHECK(summary.contains(key));
  CHECK(summary["data_wait_share"].get<double>() >= 0.0);
  CHECK(summary["data_wait_share"].get<double>() <= 1.0);
  CHECK(std::filesystem::exists(paths.out + "/val_scatter.png"));
  // val_predictions.csv holds the samples the last epoch's figures came from.
  std::ifstream csv(paths.out + "/val_predictions.csv");
  std::string line;
  std::getline(csv, line);
  CHECK(line == "sample,kind,magnitude,true_px,target_px,predicted_px");
  std::vector<double> truth, predicted;
  std::vector<ValPrediction> rows;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    REQUIRE(f.size() == 6u);
    CHECK((f[1] == "rotation" || f[1] == "lateral" || f[1] == "depth" || f[1] == "joint"));
    CHECK(std::stod(f[4]) == Approx(std::min(std::stod(f[3]), 50.0)).margin(1e-3));
    truth.push_back(std::stod(f[3]));
    predicted.push_back(std::stod(f[5]));
    ValPrediction p;
    p.kind = EnumFromName<ProposalKind>(f[1], "kind");
    p.true_px = truth.back();
    p.predicted_px = predicted.back();
    rows.push_back(p);
  }
  REQUIRE(truth.size() == 6u);
  CHECK(SpearmanRho(predicted, truth) == Approx(summary["val_spearman"].get<double>()).margin(1e-4));
  // --validate on the finished critic (given as its run folder) scores the same samples with the
  // same weights; validation.json's near range by kind is that of those samples.
  TrainPaths check = paths;
  check.out = dir.File("validate");
  const Validation validation = ValidateCritic(TinyOptions(), check, paths.out);
  CHECK(validation.critic == paths.out + "/critic.pt");
  const ValMetrics& v = validation.metrics;
  CHECK(v.count == 6);
  const auto written = nlohmann::json::parse(ReadFile(check.out + "/validation.json"));
  int near_total = 0;
  for (const auto& [kind, r] : NearSpearmanByKind(rows)) {
    const auto& k = written.at("near_by_kind").at(EnumName(kind));
    CHECK(k.at("count").get<int>() == r.count);
    CHECK(k.at("spearman").get<double>() == Approx(r.spearman).margin(1e-4));
    near_total += r.count;
  }
  CHECK(near_total == written.at("count_near").get<int>());
  CHECK(v.spearman == Approx(summary["val_spearman"].get<double>()).margin(1e-4));
  CHECK(v.mae_px == Approx(summary["val_mae_px"].get<double>()).epsilon(1e-4));
  CHECK(ReadFile(check.out + "/val_predictions.csv") == ReadFile(paths.out + "/val_predictions.csv"));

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

  // SIGTERM (ppc_train's handlers): the run stops after the epoch in progress with its checkpoint,
  // and --resume ends with the straight run's log.
  TrainPaths signalled = paths;
  signalled.out = dir.File("signalled");
  InstallStopSignals();
  std::raise(SIGTERM);
  CHECK(StopRequested());
  CHECK(StopSignal() == SIGTERM);
  const TrainSummary stopped = RunTraining(TinyOptions(), signalled);
  CHECK_FALSE(stopped.completed);
  CHECK(stopped.epochs_done == 1);
  CHECK(std::filesystem::exists(signalled.out + "/checkpoints/last.pt"));
  InstallStopSignals();  // re-armed: the first signal had restored the default action
  CHECK_FALSE(StopRequested());
  signalled.resume = true;
  CHECK(RunTraining(TinyOptions(), signalled).completed);
  CHECK(ReadFile(paths.out + "/train_log.csv") == ReadFile(signalled.out + "/train_log.csv"));
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

// Online frames (data.online_share) with the demo's datagen randomisation, and the weight average.
TrainOptions OnlineOptions() {
  TrainOptions o = TinyOptions();
  o.data.online_share = 0.5;
  o.data.online_frames_per_batch = 1;
  o.data.online_datagen_config = testing::SourceDir() + "/configs/datagen/demo.yaml";
  o.model.render_size = 64;  // = input_size: rendered without the resize
  o.train.weight_average = 0.9;
  return o;
}

TEST_CASE("TrainPipeline.OnlineFramesAreSeededAndTrainedOn", "[train]") {
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 8, 1);
  TrainOptions all_online = OnlineOptions();
  all_online.data.online_share = 1.0;
  all_online.data.online_frames_per_batch = 2;
  TrainingData online(all_online, paths), shards_only(TinyOptions(), paths);
  const auto w1 = online.MakeWorker(), w2 = online.MakeWorker(), w3 = shards_only.MakeWorker();
  const std::vector<TrainingSample> a = online.TrainBatch(*w1, 0, 0), b = online.TrainBatch(*w2, 0, 0);
  const std::vector<TrainingSample> other = online.TrainBatch(*w1, 0, 1), shard = shards_only.TrainBatch(*w3, 0, 0);
  REQUIRE(a.size() == 3);
  for (size_t i = 0; i < a.size(); ++i) {
    INFO("sample " << i);
    // Same (seed, epoch, batch): the same generated frame and proposal in another worker.
    CHECK(cv::norm(a[i].obs, b[i].obs, cv::NORM_INF) == 0);
    CHECK(a[i].true_px == b[i].true_px);
    // Generated frames: the 640 x 480 demo camera, not the shard's 320 x 240 renders.
    CHECK(cv::norm(a[i].obs, shard[i].obs, cv::NORM_INF) > 0);
    CHECK(cv::norm(a[i].obs, other[i].obs, cv::NORM_INF) > 0);
    // The segmentation target is the generated frame's visible mask: the object is in the patch.
    CHECK(cv::mean(a[i].seg)[0] > 0.05);
    CHECK(a[i].rend.rows == 64);
  }
}

TEST_CASE("TrainPipeline.GroupsOfProposalsOnOneFrame", "[train]") {
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 8, 1);
  TrainOptions o = TinyOptions();
  o.data.group_size = 3;
  o.train.batch_size = 12;
  o.train.pair_weight = 0.1;
  // Depth proposals only: a proposal keeps its frame's rotation, so equal rotations = one frame.
  o.proposals.rotation_share = o.proposals.lateral_share = o.proposals.joint_share = 0;
  TrainingData data(o, paths);
  const auto w = data.MakeWorker();
  const std::vector<TrainingSample> b = data.TrainBatch(*w, 0, 0);
  REQUIRE(b.size() == 12);
  const auto same_frame = [&b](size_t i, size_t j) {
    return b[i].proposal.cam_from_model.rotation.isApprox(b[j].proposal.cam_from_model.rotation, 1e-12);
  };
  for (size_t i = 0; i < b.size(); ++i) {
    INFO("sample " << i);
    CHECK(b[i].group == static_cast<int>(i / 3));
    CHECK(same_frame(i, i / 3 * 3));
  }
  // The groups draw their frames among the tiny shard's 6 training frames (random rotations).
  CHECK((!same_frame(0, 3) || !same_frame(0, 6) || !same_frame(0, 9)));
  CHECK(b[0].true_px != b[1].true_px);  // each proposal drawn on its own
  // A rank's share of the batch draws the same samples.
  const std::vector<TrainingSample> share = data.TrainBatch(*w, 0, 0, 2, 5);
  REQUIRE(share.size() == 3);
  for (size_t i = 0; i < share.size(); ++i) {
    CHECK(share[i].group == b[i + 2].group);
    CHECK(share[i].true_px == b[i + 2].true_px);
  }
  // The pairs of the first two groups and the pair loss by hand.
  const Batch batch = ToBatch(std::vector<TrainingSample>(b.begin(), b.begin() + 6), torch::kCPU);
  REQUIRE(batch.pair_a.defined());
  CHECK(batch.pair_a.size(0) == 6);
  const std::vector<int64_t> a(batch.pair_a.data_ptr<int64_t>(), batch.pair_a.data_ptr<int64_t>() + 6);
  const std::vector<int64_t> c(batch.pair_b.data_ptr<int64_t>(), batch.pair_b.data_ptr<int64_t>() + 6);
  CHECK(a == std::vector<int64_t>{0, 0, 1, 3, 3, 4});
  CHECK(c == std::vector<int64_t>{1, 2, 2, 4, 5, 5});
  CriticOutput out;
  const std::vector<float> e = {1, 4, 2, 10, 10, 3};
  out.error_px = torch::tensor(e);
  out.seg_logits = torch::zeros_like(batch.seg);
  const CriticLoss loss = ComputeLoss(out, batch, o.train);
  REQUIRE(loss.pair.defined());
  double expected = 0;
  for (size_t k = 0; k < 6; ++k) {
    const size_t i = static_cast<size_t>(a[k]), j = static_cast<size_t>(c[k]);
    expected += std::abs((e[i] - e[j]) - (b[i].target_px - b[j].target_px));
  }
  CHECK(loss.pair.item<double>() == Approx(expected / 6).epsilon(1e-5));
  CHECK(loss.total.item<double>() == Approx(o.train.reproj_weight * loss.l1.item<double>() +
                                            o.train.seg_weight * loss.bce.item<double>() + 0.1 * expected / 6)
                                         .epsilon(1e-5));
  // Ungrouped samples make no pairs; a pair weight needs groups.
  CHECK(!ToBatch(TrainingData(TinyOptions(), paths).TrainBatch(*w, 0, 0), torch::kCPU).pair_a.defined());
  o.data.group_size = 1;
  CHECK_THROWS_WITH(o.Check(), Catch::Contains("data.group_size > 1"));
}

TEST_CASE("TrainPipeline.ValidationInFrames", "[train]") {
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 8, 1);
  TrainOptions o = TinyOptions();
  o.data.val_samples = 6;
  o.data.val_group_size = 3;
  o.proposals.rotation_share = o.proposals.lateral_share = o.proposals.joint_share = 0;
  const auto grouped = TrainingData(o, paths).ValidationBatches(4);
  const auto plain = TrainingData(TinyOptions(), paths).ValidationBatches(4);
  std::vector<TrainingSample> g, p;
  for (const auto& b : grouped) g.insert(g.end(), b.begin(), b.end());
  for (const auto& b : plain) p.insert(p.end(), b.begin(), b.end());
  REQUIRE(g.size() == 6);
  for (size_t i = 0; i < g.size(); ++i) {
    INFO("sample " << i);
    CHECK(g[i].group == static_cast<int>(i / 3));
    CHECK(g[i].proposal.cam_from_model.rotation.isApprox(g[i / 3 * 3].proposal.cam_from_model.rotation, 1e-12));
    CHECK(p[i].group == -1);  // the default validation set is the one of every earlier run
  }
}

TEST_CASE("TrainPipeline.OnlineFramesFromAnOldResolvedConfigWithARunRecord", "[train]") {
  // Shard folders of ppc before run.yaml kept the run record in resolved_config.yaml; the online
  // frames still read it (the record ignored), and an unknown key elsewhere is still an error.
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 8, 1);
  TrainOptions o = OnlineOptions();
  o.data.online_share = 1.0;
  std::string yaml = ReadFile(o.data.online_datagen_config);
  WriteFileAtomic(dir.File("old.yaml"), yaml + "\nrun: {format: hdf5, seed: 1, num_shards: 3, obj_ids: [1]}\n");
  o.data.online_datagen_config = dir.File("old.yaml");
  TrainingData old(o, paths);
  const auto w = old.MakeWorker();
  CHECK(old.TrainBatch(*w, 0, 0).size() == 3);
  WriteFileAtomic(dir.File("bad.yaml"), yaml + "\nruns: {seed: 1}\n");
  o.data.online_datagen_config = dir.File("bad.yaml");
  REQUIRE_THROWS_WITH(TrainingData(o, paths), Catch::Contains("bad.yaml") && Catch::Contains("runs"));
}

// ppc_train --init: a critic starts from a ppc critic's used weights (its average), whose model
// options and patch geometry must be the run's, except dropout and the render size.
TEST_CASE("TrainPipeline.InitStartsFromAPpcCritic", "[train]") {
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 8, 1);
  paths.out = dir.File("base");
  TrainOptions base = TinyOptions();
  base.train.weight_average = 0.9;
  REQUIRE(RunTraining(base, paths).completed);
  const auto same = [](Critic& a, Critic& b) {
    const auto pb = b->named_parameters();
    bool equal = true;
    for (const auto& item : a->named_parameters()) equal = equal && torch::equal(item.value(), pb[item.key()]);
    return equal;
  };
  TrainOptions fine = TinyOptions();
  fine.train.init = paths.out;  // a run folder: its critic.pt
  fine.model.dropout = 0.1;     // training-only, may differ
  TrainModel m(fine, torch::Device(torch::kCPU));
  Critic used = LoadCriticForInference(paths.out + "/critic.pt");
  CHECK(same(m.critic, used));
  TrainModel scratch(TinyOptions(), torch::Device(torch::kCPU));
  CHECK_FALSE(same(scratch.critic, used));
  // The init critic's contract must be the run's.
  TrainOptions wide = fine;
  wide.model.fc_hidden = 32;
  REQUIRE_THROWS_WITH(TrainModel(wide, torch::Device(torch::kCPU)),
                      Catch::Contains("train.init") && Catch::Contains("fc_hidden: 16 -> 32"));
  TrainOptions zoom = fine;
  zoom.sample.zoom_scale = 1.5;
  REQUIRE_THROWS_WITH(TrainModel(zoom, torch::Device(torch::kCPU)),
                      Catch::Contains("patch geometry") && Catch::Contains("zoom_scale: 1.2 -> 1.5"));
  // The render size (and supersampling) may differ: the weights do not depend on it.
  TrainOptions sharper = fine;
  sharper.model.render_size = sharper.model.input_size;
  sharper.model.render_supersample = 2;
  REQUIRE(sharper.model.RenderSize() != base.model.RenderSize());
  TrainModel m_sharper(sharper, torch::Device(torch::kCPU));
  CHECK(same(m_sharper.critic, used));
  TrainOptions both = fine;
  both.train.pretrained = "flownet2s.ppcw";
  CHECK_THROWS_WITH(both.Check(), Catch::Contains("exclude each other"));
  // A fine-tune runs and records where it started.
  TrainPaths tuned = paths;
  tuned.out = dir.File("tuned");
  REQUIRE(RunTraining(fine, tuned).completed);
  CHECK(ReadFile(tuned.out + "/resolved_config.yaml").find("init: " + paths.out) != std::string::npos);
}

TEST_CASE("TrainPipeline.ResumeChangedConfigRendersAtAnotherSize", "[train]") {
  // A finished run continued by a longer schedule with the proposal rendered at another size (the
  // generic critic's phase 2, configs/train/generic_128.yaml): only with --resume-changed-config,
  // and the checkpoint then records the new size. Another input size stays an error.
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 8, 1);
  paths.out = dir.File("run");
  TrainOptions first = TinyOptions();
  first.train.epochs = 2;
  REQUIRE(RunTraining(first, paths).completed);  // render size 0: S/2 = 32 px
  TrainOptions longer = first;
  longer.train.epochs = 3;
  longer.model.render_size = 64;
  paths.resume = true;
  CHECK_THROWS_WITH(RunTraining(longer, paths), Catch::Contains("model.render_size: 0 -> 64"));
  paths.resume_changed_config = true;
  REQUIRE(RunTraining(longer, paths).completed);
  CHECK(ReadCriticContract(paths.out + "/critic.pt").patch.render_size == 64);
  CHECK(ReadFile(paths.out + "/epochs.csv").find("\n3,") != std::string::npos);
  TrainOptions other_input = longer;
  other_input.train.epochs = 4;
  other_input.model.input_size = 32;
  CHECK_THROWS_AS(RunTraining(other_input, paths), std::exception);
}

// --resume across a ppc upgrade: a key the checkpoint's config lacks is no change when its value is
// its default (ppc gained it since, and its default does what ppc did before); at another value it is.
TEST_CASE("TrainPipeline.ResumeAcceptsKeysAddedSinceAtTheirDefault", "[train]") {
  testing::TempDir dir;
  TrainOptions o = TinyOptions();
  const YAML::Node now = OptionsToYaml(o);
  YAML::Node old = YAML::Clone(now);
  old["train"].remove("init");
  Critic critic(o.model);
  CheckpointState state;
  state.config_yaml = YAML::Dump(old);
  state.patch = o.Patches();
  SaveCheckpoint(dir.File("last.pt"), critic, nullptr, state);
  const std::string defaults = YAML::Dump(OptionsToYaml(TrainOptions()));
  CHECK(CheckResume(dir.File("last.pt"), YAML::Dump(now), false, defaults));
  CHECK_THROWS_WITH(CheckResume(dir.File("last.pt"), YAML::Dump(now), false), Catch::Contains("train.init: (absent)"));
  o.train.init = "generic";
  CHECK_THROWS_WITH(CheckResume(dir.File("last.pt"), YAML::Dump(OptionsToYaml(o)), false, defaults),
                    Catch::Contains("train.init: (absent) -> generic"));
}

// Data parallelism (issue 17): ppc_train as 2 processes on loopback (RANK/WORLD_SIZE) learns the
// weights of 1 process at the same global batch, within float tolerance (no BatchNorm, no dropout:
// those draw per rank).
TEST_CASE("TrainPipeline.TwoProcessesTrainAsOne", "[train]") {
  if (!DistributedAvailable()) {
    WARN("built without Gloo (libgloo-dev): the 2-process training is not tested");
    return;
  }
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 12, 1);
  TrainOptions o = TinyOptions();
  o.model.dropout = 0;
  o.train.batch_size = 4;
  o.data.workers = 1;
  WriteYamlFile(OptionsToYaml(o), dir.File("tiny.yaml"));
  const char* bin = std::getenv("PPC_BINARY_DIR");
  const std::string exe = std::string(bin ? bin : ".") + "/train/ppc_train";
  const std::string common =
      exe + " --config " + dir.File("tiny.yaml") + " --dataset " + DemoRoot() + " --obj 1 --shards " + paths.shards;
  REQUIRE(std::system((common + " --out " + dir.File("single") + " > " + dir.File("single.log") + " 2>&1").c_str()) ==
          0);
  const std::string world =
      "WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=" + std::to_string(20000 + getpid() % 20000);
  const auto rank = [&](int r) {
    return "RANK=" + std::to_string(r) + " " + world + " " + common + " --out " + dir.File("multi") + " > " +
           dir.File("rank" + std::to_string(r) + ".log") + " 2>&1";
  };
  const std::string both = "bash -c '" + rank(0) + " & p=$!; " + rank(1) + "; b=$?; wait $p; exit $(( $? | b ))'";
  const int rc = std::system(both.c_str());
  INFO(ReadFile(dir.File("rank0.log")) + ReadFile(dir.File("rank1.log")));
  REQUIRE(rc == 0);
  CHECK(ReadFile(dir.File("rank0.log")).find("rank 0 of 2") != std::string::npos);
  Critic one = LoadCriticForInference(dir.File("single/critic.pt"));
  Critic two = LoadCriticForInference(dir.File("multi/critic.pt"));
  const auto p2 = two->named_parameters();
  double worst = 0;
  for (const auto& item : one->named_parameters())
    worst = std::max(worst, (item.value() - p2[item.key()]).abs().max().item<double>());
  CHECK(worst < 1e-4);
  CHECK(ReadFile(dir.File("rank1.log")).find("rank 1 of 2") != std::string::npos);
  // The losses rank 0 logged are the global batch's: epoch by epoch those of the single process.
  const auto losses = [](const std::string& csv) {
    std::vector<double> out;
    std::istringstream in(ReadFile(csv));
    std::string line;
    std::getline(in, line);  // header: epoch,lr,train_loss,...
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string epoch, lr, loss;
      std::getline(fields, epoch, ',');
      std::getline(fields, lr, ',');
      std::getline(fields, loss, ',');
      out.push_back(std::stod(loss));
    }
    return out;
  };
  const std::vector<double> single = losses(dir.File("single/epochs.csv")),
                            multi = losses(dir.File("multi/epochs.csv"));
  REQUIRE(single.size() == 3);
  REQUIRE(multi.size() == 3);
  for (int e = 0; e < 3; ++e) CHECK(multi[e] == Approx(single[e]).epsilon(1e-4));
}

TEST_CASE("TrainPipeline.OnlineFramesWeightAverageResume", "[train]") {
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 8, 1);
  paths.out = dir.File("straight");
  REQUIRE(RunTraining(OnlineOptions(), paths).completed);
  // critic.pt holds the average, which differs from the last weights.
  Critic averaged = LoadCriticForInference(paths.out + "/critic.pt");
  const std::string last_pt = paths.out + "/checkpoints/last.pt";
  Critic last(ReadCriticContract(last_pt).model);
  LoadCheckpoint(last_pt, last, nullptr);  // the last weights themselves
  bool differs = false;
  const auto pl = last->named_parameters();
  for (const auto& item : averaged->named_parameters())
    differs = differs || !torch::equal(item.value(), pl[item.key()]);
  CHECK(differs);
  // A last.pt is used with its average (LoadCriticWeights): what critic.pt holds.
  Critic used = LoadCriticForInference(last_pt);
  const auto pu = used->named_parameters();
  for (const auto& item : averaged->named_parameters()) CHECK(torch::equal(item.value(), pu[item.key()]));

  TrainOptions first = OnlineOptions();
  first.train.stop_after_epochs = 2;
  TrainPaths resumed = paths;
  resumed.out = dir.File("resumed");
  CHECK_FALSE(RunTraining(first, resumed).completed);
  resumed.resume = true;
  REQUIRE(RunTraining(OnlineOptions(), resumed).completed);
  Critic b = LoadCriticForInference(resumed.out + "/critic.pt");
  const auto pb = b->named_parameters();
  for (const auto& item : averaged->named_parameters()) {
    INFO(item.key());
    CHECK(torch::equal(item.value(), pb[item.key()]));
  }
  CHECK(ReadFile(paths.out + "/train_log.csv") == ReadFile(resumed.out + "/train_log.csv"));
  CHECK(ReadFile(paths.out + "/epochs.csv") == ReadFile(resumed.out + "/epochs.csv"));
}

// --resume compares the online frames' randomisation itself, not only the path of its YAML (all
// that the training config holds): an edited datagen YAML under the same name is refused, naming
// the key, before anything in the run folder is written.
TEST_CASE("TrainPipeline.ResumeComparesTheOnlineRandomisation", "[train]") {
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 8, 1);
  paths.out = dir.File("run");
  const std::string yaml = dir.File("randomisation.yaml");
  const std::string demo = ReadFile(testing::SourceDir() + "/configs/datagen/demo.yaml");
  REQUIRE(demo.find("  share: 0.5\n") != std::string::npos);  // occlusion.share
  WriteFileAtomic(yaml, demo);
  TrainOptions o = OnlineOptions();
  o.data.online_datagen_config = yaml;
  o.train.stop_after_epochs = 1;
  CHECK_FALSE(RunTraining(o, paths).completed);
  const std::string record = paths.out + "/online_datagen_config.yaml";
  REQUIRE(std::filesystem::exists(record));
  DatagenOptions recorded;
  ReadOptions(LoadConfigYaml(record), record + ":", &recorded);  // a datagen YAML ppc_datagen reads back
  CHECK(recorded.occlusion.share == 0.5);
  const std::string now = ReadFile(record);

  // Edited under the same name: refused before anything is written.
  std::string edited = demo;
  edited.replace(edited.find("  share: 0.5\n"), 13, "  share: 0.25\n");
  WriteFileAtomic(yaml, edited);
  paths.resume = true;
  const std::string epochs = ReadFile(paths.out + "/epochs.csv");
  CHECK_THROWS_WITH(RunTraining(o, paths), Catch::Contains("online frames' randomisation differs") &&
                                               Catch::Contains("occlusion.share: 0.5 -> 0.25") &&
                                               Catch::Contains("--resume-changed-config"));
  CHECK(ReadFile(record) == now);
  CHECK(ReadFile(paths.out + "/epochs.csv") == epochs);
  {
    testing::LogCapture warnings;  // --resume-changed-config: goes on, a warning per key
    CheckResumeOnlineFrames(record, YAML::Dump(LoadConfigYaml(yaml)), true);
    CHECK_THAT(warnings.text(), Catch::Contains("warning") && Catch::Contains("occlusion.share: 0.5 -> 0.25"));
  }
  // A key the record lacks (ppc gained it since) is no change at its default, a change otherwise.
  YAML::Node old = LoadConfigYaml(record);
  old.remove("sensor");
  WriteFileAtomic(record, YAML::Dump(old));
  CHECK_NOTHROW(CheckResumeOnlineFrames(record, now, false));
  DatagenOptions noisy = recorded;
  noisy.sensor.read_noise_max = 2.5;
  CHECK_THROWS_WITH(CheckResumeOnlineFrames(record, YAML::Dump(OptionsToYaml(noisy)), false),
                    Catch::Contains("sensor.read_noise_max: (absent) -> 2.5"));
  // No record (a run of an older ppc): a warning line, the run goes on and records it.
  std::filesystem::remove(record);
  WriteFileAtomic(yaml, demo);
  testing::LogCapture warnings;
  o.train.stop_after_epochs = 2;
  CHECK_FALSE(RunTraining(o, paths).completed);
  CHECK_THAT(warnings.text(), Catch::Contains("warning") && Catch::Contains("no " + record));
  CHECK(ReadFile(record) == now);
}

TEST_CASE("TrainPipeline.OnlineFramesNeedARandomisation", "[train]") {
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 4, 1);
  paths.out = dir.File("out");
  TrainOptions o = OnlineOptions();
  o.data.online_datagen_config = "";
  REQUIRE_THROWS_WITH(RunTraining(o, paths), Catch::Contains("resolved_config.yaml"));
}

TEST_CASE("TrainPipeline.SymmetryAwareTargetOfTheTwinPose", "[train]") {
  // Object 4 of the demo set is exactly 180-degree symmetric about z: the proposal gt * twin looks
  // the same as gt, so its symmetry-aware target is 0, while the plain eq. (1) error is large.
  BopDataset dataset(DemoRoot());
  const ObjectInfo& info = dataset.object_info(4);
  REQUIRE(info.IsSymmetric());
  const std::vector<Rigid3d> sym = info.SymmetryTransforms(5.0);
  REQUIRE(sym.size() == 2);
  Renderer renderer;
  SampleObject object = DemoSampleObject(4, renderer);
  Observation obs;
  obs.rgb = cv::Mat(240, 320, CV_8UC3, cv::Scalar(40, 80, 120));
  obs.mask_visib = cv::Mat::zeros(240, 320, CV_8UC1);
  obs.k = Intrinsics{300, 300, 160, 120};
  obs.cam_from_model = Rigid3d(ExpSO3(Eigen::Vector3d(0.4, -0.2, 0.3)), Eigen::Vector3d(0, 0, 600));
  Proposal twin;
  twin.cam_from_model = obs.cam_from_model * sym[1];
  SampleOptions so;
  PatchGeometry patch;
  patch.input_size = 64;
  patch.render_size = 32;
  patch.zoom_scale = so.zoom_scale;
  const TrainingSample plain = BuildSample(obs, twin, object, so, patch, renderer);
  object.symmetries = sym;
  const TrainingSample aware = BuildSample(obs, twin, object, so, patch, renderer);
  CHECK(plain.true_px > 100.0);
  CHECK(aware.true_px == Approx(0.0).margin(1e-6));
  // Away from both, the symmetry-aware target is the smaller of the two plain errors.
  Proposal off = twin;
  off.cam_from_model.translation += Eigen::Vector3d(6, 0, 0);
  const TrainingSample near_twin = BuildSample(obs, off, object, so, patch, renderer);
  CHECK(near_twin.true_px > 0.0);
  CHECK(near_twin.true_px < plain.true_px);
}

TEST_CASE("TrainPipeline.ColourMatchedSampleSeesTheRenderingsColours", "[train]") {
  // sample.colour_match: the observed patch of a tinted frame is taken from the frame mapped at
  // the proposal, so inside the silhouette its colours come back to the untinted rendering's;
  // "off" keeps the tint, and the target does not depend on the mapping.
  Renderer renderer;
  const SampleObject object = DemoSampleObject(2, renderer);
  Observation obs;
  obs.k = Intrinsics{300, 300, 160, 120};
  obs.cam_from_model = Rigid3d(ExpSO3(Eigen::Vector3d(0.4, -0.2, 0.3)), Eigen::Vector3d(0, 0, 600));
  const testing::ObjectFrame frame =
      testing::RenderOnGrey(renderer, object.mesh_id, obs.cam_from_model, obs.k, 320, 240);
  obs.rgb = testing::Tint(frame.rgb, cv::Scalar(0.6, 1.5, 1.8), cv::Scalar(0, 10, 20));
  obs.mask_visib = frame.silhouette;
  Proposal proposal;
  proposal.cam_from_model = obs.cam_from_model;
  SampleOptions so;
  REQUIRE(so.colour_match == "off");
  PatchGeometry patch;
  patch.input_size = 64;
  patch.render_size = 64;
  patch.zoom_scale = so.zoom_scale;
  const TrainingSample plain = BuildSample(obs, proposal, object, so, patch, renderer);
  so.colour_match = "affine";
  const TrainingSample mapped = BuildSample(obs, proposal, object, so, patch, renderer);
  cv::Mat grey, inside;
  cv::cvtColor(plain.rend, grey, cv::COLOR_RGB2GRAY);
  inside = grey > 8;
  REQUIRE(cv::countNonZero(inside) > 500);
  const cv::Scalar want = cv::mean(plain.rend, inside), kept = cv::mean(plain.obs, inside),
                   got = cv::mean(mapped.obs, inside);
  for (int c = 0; c < 3; ++c) {
    CAPTURE(c);
    CHECK(std::abs(got[c] - want[c]) < 8.0);
    CHECK(std::abs(kept[c] - want[c]) > 25.0);  // the tint was large: the test can fail
  }
  CHECK(mapped.true_px == plain.true_px);
  CHECK(cv::norm(mapped.rend, plain.rend, cv::NORM_INF) == 0.0);
  so.colour_match = "sepia";
  CHECK_THROWS(so.Check());
}

TEST_CASE("TrainPipeline.SilhouetteMismatchTarget", "[train]") {
  // The demo box (object 2): no mismatch at the true pose, a band along the edges after a lateral
  // shift, whose area grows with the shift.
  Renderer renderer;
  const SampleObject object = DemoSampleObject(2, renderer);
  const Intrinsics k{300, 300, 160, 120};
  const Rigid3d gt(ExpSO3(Eigen::Vector3d(0.4, -0.2, 0.3)), Eigen::Vector3d(0, 0, 600));
  const ZoomWindow window = ComputeZoomWindow(k, gt, object.diameter_mm, 1.2);
  const cv::Mat same = SilhouetteMismatch(renderer, object, k, window, 64, gt, gt);
  REQUIRE(same.rows == 4);
  CHECK(cv::sum(same)[0] == 0.0);
  double previous = 0;
  for (double shift_mm : {2.0, 6.0, 12.0}) {
    Rigid3d moved = gt;
    moved.translation.x() += shift_mm;
    const cv::Mat m = SilhouetteMismatch(renderer, object, k, window, 64, moved, gt);
    double lo, hi;
    cv::minMaxLoc(m, &lo, &hi);
    CHECK(lo >= 0.0);
    CHECK(hi <= 1.0);
    // Area of the symmetric difference ~ 2 * shift * silhouette height, in patch pixels.
    const double area_px = cv::sum(m)[0] * 16 * 16;
    const double shift_px = shift_mm * k.fx / gt.translation.z() * window.Scale(64);
    INFO("shift " << shift_mm << " mm = " << shift_px << " patch px: mismatch area " << area_px << " px");
    CHECK(area_px > previous);
    CHECK(area_px > 2 * shift_px * 10);  // the box is more than 10 patch px tall
    CHECK(area_px < 2 * shift_px * 64);
    previous = area_px;
  }
}

TEST_CASE("TrainPipeline.MismatchHeadTrains", "[train]") {
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 8, 1);
  paths.out = dir.File("run");
  TrainOptions o = TinyOptions();
  o.model.mismatch_head = true;
  o.train.mismatch_weight = 0.3;
  const TrainSummary s = RunTraining(o, paths);
  CHECK(s.completed);
  Critic critic = LoadCriticForInference(paths.out + "/critic.pt");
  CHECK(critic->named_parameters().contains("mismatch_head.weight"));
  o.train.mismatch_weight = 0;  // a head without its loss is refused
  CHECK_THROWS_WITH(RunTraining(o, paths), Catch::Contains("mismatch_head"));
}

TEST_CASE("TrainPipeline.MissingObjectInShards", "[train]") {
  testing::TempDir dir;
  TrainPaths paths = TinyRun(dir, 4, 2);
  paths.out = dir.File("out");
  REQUIRE_THROWS_WITH(RunTraining(TinyOptions(), paths), Catch::Contains("no shard sample of object 2"));
}

}  // namespace
}  // namespace ppc
