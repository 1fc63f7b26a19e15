#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "core/io/bop/dataset.h"
#include "core/io/bop/gt_info.h"
#include "core/io/bop/targets.h"
#include "core/io/image.h"
#include "core/io/mesh.h"
#include "core/io/shards/manifest.h"
#include "core/io/shards/shard_reader.h"
#include "core/io/shards/shard_writer.h"
#include "core/synth/datagen_options.h"
#include "core/synth/synth_run.h"
#include "core/util/config.h"
#include "core/util/fs.h"
#include "datagen/datagen_run.h"
#include "tests/datagen/datagen_test_support.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

// A 400 x 300 camera with objects ~100-150 px across, LM-O occlusion settings.
const char* kBopConfig =
    "camera: {width: 400, height: 300, fx: 500, fy: 500, cx: 199.5, cy: 149.5}\n"
    "placement: {depth_min_mm: 350, depth_max_mm: 500}\n"
    "occlusion: {share: 0.5, count: 2, min_visible_px: 200}\n"
    "output: {frames: 40, frames_per_shard: 20, rgb_format: .png}\n";

// Small frames for the statistics and the byte-identity checks.
const char* kSmallConfig =
    "camera: {width: 128, height: 96, fx: 160, fy: 160, cx: 63.5, cy: 47.5}\n"
    "placement: {depth_min_mm: 300, depth_max_mm: 400}\n"
    "occlusion: {share: 0.3, count: 2, min_visible_px: 200}\n"
    "hsv_noise: {enabled: true}\n"
    "output: {frames: 15, frames_per_shard: 5}\n";

// The filled convex hull of the model's vertices projected under `pose`.
cv::Mat HullMask(const Mesh& mesh, const Rigid3d& pose, const Intrinsics& k, cv::Size size) {
  std::vector<cv::Point2f> pts;
  for (int i = 0; i < mesh.NumVertices(); ++i) {
    const Eigen::Vector2d uv = k.Project(pose * mesh.vertices.col(i).cast<double>());
    pts.emplace_back(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(pts, hull);
  std::vector<cv::Point> fixed;  // 4 fractional bits
  for (const auto& p : hull) fixed.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));
  cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
  cv::fillConvexPoly(mask, fixed, cv::Scalar(255), cv::LINE_8, 4);
  return mask;
}

double IoU(const cv::Mat& a, const cv::Mat& b) {
  const double inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
  return uni > 0 ? inter / uni : 1.0;
}

TEST_CASE("Datagen.BopSplitMatchesGeometry", "[datagen]") {
  testing::TempDir dir;
  testing::WriteConvexModelSet(dir.path());
  const std::string config = testing::WriteConfig(dir.File("bop.yaml"), kBopConfig);
  DatagenArgs args;
  args.config = config;
  args.dataset = dir.path();
  args.obj_ids = {1, 2, 3};
  args.out = dir.File("test_synth");
  args.format = SynthFormat::kBop;
  args.seed = 5;
  const DatagenSummary summary = RunDatagen(args);
  CHECK(summary.frames == 40);
  CHECK(summary.shards_built == 2);
  const BopDataset dataset(dir.path());
  std::map<int, Mesh> meshes;
  for (int id : {1, 2, 3}) meshes[id] = LoadMesh(dataset.ModelPath(id));
  const auto targets = ReadTargets(dir.File("test_synth_targets_bop19.json"));  // at the root, per split
  int checked = 0, occluded = 0, visible_targets = 0;
  for (int scene_id : dataset.SceneIds("test_synth")) {
    const Scene& scene = dataset.LoadScene("test_synth", scene_id);
    for (const auto& [im_id, gts] : scene.gt) {
      const cv::Mat rgb = ReadImageRgb(dataset.RgbPath("test_synth", scene_id, im_id));
      REQUIRE(rgb.size() == cv::Size(400, 300));
      occluded += gts.size() > 1;
      for (size_t i = 0; i < gts.size(); ++i) {
        const cv::Mat mask = ReadImageGray(dataset.MaskPath("test_synth", scene_id, im_id, static_cast<int>(i)));
        const cv::Mat visib = ReadImageGray(dataset.MaskVisibPath("test_synth", scene_id, im_id, static_cast<int>(i)));
        const GtInfo& info = scene.gt_info.at(im_id)[i];
        const cv::Mat hull =
            HullMask(meshes[gts[i].obj_id], gts[i].cam_from_model, scene.camera.at(im_id).k, rgb.size());
        INFO("scene " << scene_id << " im " << im_id << " gt " << i);
        if (cv::countNonZero(hull) > 500) CHECK(IoU(mask > 0, hull > 0) >= 0.95);
        // Objects cut by the border count their whole silhouette (calc_gt_info's 3x canvas).
        if (TouchesBorder(mask)) {
          CHECK(info.px_count_all >= cv::countNonZero(mask));
        } else {
          CHECK(info.px_count_all == cv::countNonZero(mask));
        }
        CHECK(info.px_count_visib == cv::countNonZero(visib));
        CHECK(cv::countNonZero(visib & ~mask) == 0);
        CHECK(info.visib_fract == Approx(info.px_count_all ? double(info.px_count_visib) / info.px_count_all : 0.0));
        if (info.px_count_visib > 0) {
          const cv::Rect r = cv::boundingRect(visib);
          CHECK(info.bbox_visib == std::array<int, 4>{r.x, r.y, r.width - 1, r.height - 1});  // BOP: max - min
        }
        if (i == 0) CHECK(info.px_count_visib >= 200);  // the target of the frame
        if (i == 0) visible_targets += info.visib_fract >= 0.1;
        ++checked;
      }
    }
  }
  CHECK(checked > 40);
  CHECK(occluded > 5);
  CHECK(occluded < 35);
  // Each frame's target is a test target if at least 10 % of it is visible (BOP's targets rule).
  CHECK(static_cast<int>(targets.size()) == visible_targets);
  CHECK(visible_targets > 20);

  // Several targets per frame (test sets): each annotated and visible.
  args.out = dir.File("multi");
  args.frames = 4;
  args.overrides = {"output.targets_per_frame=2", "occlusion.share=0"};
  RunDatagen(args);
  const auto multi = ReadTargets(BopDataset(dir.path()).TargetsPath("multi"));
  REQUIRE(multi.size() == 8);
  CHECK(multi[0].obj_id == 1);
  CHECK(multi[1].obj_id == 2);
  const BopDataset multi_dataset(dir.path());  // LoadScene's Scene lives in the dataset's cache
  const Scene& scene = multi_dataset.LoadScene("multi", 0);
  for (const auto& [im_id, infos] : scene.gt_info) {
    REQUIRE(infos.size() == 2);
    for (const GtInfo& info : infos) CHECK(info.px_count_visib >= 200);
  }

  // Rotations drawn from a split's ground truth (the training pose distribution).
  std::vector<Eigen::Matrix3d> split_rotations;
  for (int scene_id : dataset.SceneIds("test_synth")) {
    for (const auto& [im_id, gts] : dataset.LoadScene("test_synth", scene_id).gt) {
      for (const GtInstance& gt : gts) {
        if (gt.obj_id == 2) split_rotations.push_back(gt.cam_from_model.rotation);
      }
    }
  }
  args.format = SynthFormat::kHdf5;
  args.obj_ids = {2};
  args.out = dir.File("split_rot");
  args.frames = 6;
  args.overrides = {"placement.rotation=split", "placement.rotation_split=test_synth"};
  RunDatagen(args);
  const ShardReader reader(ListCompleteShards(ShardDirForObject(args.out, 2)).at(0));
  for (int i = 0; i < reader.size(); ++i) {
    const Eigen::Matrix3d r = reader.ReadMeta(i).cam_from_model.rotation;
    double best = 1e9;
    for (const auto& s : split_rotations) best = std::min(best, (s - r).norm());
    CHECK(best < 1e-6);  // the JSON round trip keeps ~1e-8
  }
}

TEST_CASE("Datagen.OccludedShareAndVisibility", "[datagen]") {
  testing::TempDir dir;
  testing::WriteConvexModelSet(dir.path());
  DatagenArgs args;
  args.config = testing::WriteConfig(dir.File("small.yaml"), kSmallConfig);
  args.dataset = dir.path();
  args.obj_ids = {2};
  args.out = dir.File("out");
  args.frames = 800;
  args.overrides = {"output.frames_per_shard=400"};
  const DatagenSummary summary = RunDatagen(args);
  REQUIRE(summary.frames == 800);
  int occluded = 0, partly_hidden = 0;
  for (const std::string& path : ListCompleteShards(ShardDirForObject(args.out, 2))) {
    const ShardReader reader(path);
    for (int i = 0; i < reader.size(); ++i) {
      const ShardSample s = reader.ReadMeta(i);
      CHECK(s.px_count_visib >= 200);
      CHECK(s.obj_id == 2);
      if (!s.occluder_ids.empty()) {
        ++occluded;
        CHECK(s.occluder_ids.size() == 2);
        partly_hidden += s.px_count_visib < s.px_count_all;
      }
    }
  }
  CHECK(std::abs(occluded / 800.0 - 0.3) <= 0.05);
  CHECK(partly_hidden > 0);
}

TEST_CASE("Datagen.DeterministicShardsAnyOrderAndAfterKill", "[datagen]") {
  testing::TempDir dir;
  testing::WriteConvexModelSet(dir.path());
  const std::string config = testing::WriteConfig(dir.File("small.yaml"), kSmallConfig);
  const std::string common = "--config " + config + " --dataset " + dir.path() + " --obj 1,3 --seed 9 --out ";
  REQUIRE(testing::RunDatagenExe(common + dir.File("a")) == 0);
  REQUIRE(testing::RunDatagenExe(common + dir.File("b")) == 0);
  const auto a = testing::ReadTree(dir.File("a"));
  CHECK(a.count("obj_000001/shard_00002.h5") == 1);
  CHECK(a.count("obj_000003/manifest.json") == 1);
  CHECK(a == testing::ReadTree(dir.File("b")));
  // The run record is kept apart from the configuration it resolved: resolved_config.yaml reads
  // back as a datagen config, run.yaml holds the command line's record.
  const YAML::Node resolved = YAML::Load(a.at("resolved_config.yaml"));
  CHECK_FALSE(resolved["run"]);
  const DatagenOptions back = LoadOptions<DatagenOptions>(dir.File("a/resolved_config.yaml"));
  CHECK(back.output.frames == LoadOptions<DatagenOptions>(config).output.frames);
  const YAML::Node run = YAML::Load(a.at("run.yaml"));
  CHECK(run["seed"].as<int>() == 9);
  CHECK(run["format"].as<std::string>() == "hdf5");
  CHECK(run["obj_ids"].size() == 2);
  // Array-job style: shards one at a time, in reverse order.
  for (int s : {2, 0, 1}) {
    REQUIRE(testing::RunDatagenExe(common + dir.File("c") + " --shard-index " + std::to_string(s)) == 0);
  }
  CHECK(a == testing::ReadTree(dir.File("c")));
  // Killed after 8 frames (in the middle of shard 1 of object 1), then restarted.
  CHECK(testing::RunDatagenExe(common + dir.File("d"), "PPC_DATAGEN_ABORT_AFTER_FRAMES=8") == 75);
  const auto partial = testing::ReadTree(dir.File("d"));
  CHECK(partial.count("obj_000001/shard_00000.h5") == 1);
  CHECK(partial.count("obj_000001/shard_00001.h5") == 0);  // nothing half-written looks finished
  CHECK(ReadManifest(ShardDirForObject(dir.File("d"), 1)).size() == 1);
  REQUIRE(testing::RunDatagenExe(common + dir.File("d")) == 0);
  CHECK(a == testing::ReadTree(dir.File("d")));
  // A rerun skips finished shards and changes nothing; another seed into the same folder is refused.
  REQUIRE(testing::RunDatagenExe(common + dir.File("d")) == 0);
  CHECK(a == testing::ReadTree(dir.File("d")));
  // Fewer objects into the same folder: an object's shards do not depend on the others, so they are
  // reused as they are (only run.yaml says the new list).
  REQUIRE(testing::RunDatagenExe("--config " + config + " --dataset " + dir.path() + " --obj 3 --seed 9 --out " +
                                 dir.File("d")) == 0);
  const auto fewer = testing::ReadTree(dir.File("d"));
  for (const auto& [name, bytes] : a) {
    INFO(name);
    if (name != "run.yaml") CHECK(fewer.at(name) == bytes);
  }
  CHECK(testing::RunDatagenExe("--config " + config + " --dataset " + dir.path() + " --obj 1 --seed 10 --out " +
                               dir.File("d")) != 0);
  CHECK(testing::ReadTree(dir.File("d")) == fewer);  // refused before anything was written
  // Another seed gives other frames.
  REQUIRE(testing::RunDatagenExe("--config " + config + " --dataset " + dir.path() + " --obj 1,3 --seed 10 --out " +
                                 dir.File("e")) == 0);
  CHECK(testing::ReadTree(dir.File("e")).at("obj_000001/shard_00000.h5") != a.at("obj_000001/shard_00000.h5"));
}

// A complete one-sample shard of object 1 whose header says it was made with `hash` (seed 9).
void WriteShardWithHash(const std::string& path, const std::string& hash) {
  ShardHeader header;
  header.config_hash = hash;
  header.base_seed = 9;
  EnsureDirectory(std::filesystem::path(path).parent_path().string());
  ShardWriter writer(path, header);
  ShardSample s;
  s.rgb = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 20, 30));
  s.mask = s.mask_visib = cv::Mat(24, 32, CV_8UC1, cv::Scalar(255));
  s.k = Intrinsics{50, 50, 16, 12};
  s.obj_id = 1;
  writer.Add(s);
  writer.Finish();
}

// Shards made by an earlier ppc carry the hash it gave them: of the whole run record (before the
// target objects left the hash), of a configuration without the keys ppc gained since, or of the
// record kept inside resolved_config.yaml (before run.yaml). Read from OUT's run files, they are
// still this run's shards when that run is this one and a shard of OUT carries the hash; any real
// difference is listed instead.
TEST_CASE("Datagen.ShardsOfAnEarlierPpcAreRecognised", "[datagen]") {
  testing::TempDir dir;
  const DatagenOptions options = LoadOptions<DatagenOptions>(testing::WriteConfig(dir.File("c.yaml"), kSmallConfig));
  SynthRunRecord record;
  record.seed = 9;
  record.num_shards = 3;
  record.obj_ids = {1, 3};
  const std::string out = dir.File("out"), shards = ShardDirForObject(out, 1);
  CHECK(AcceptedShardHashes(out, options, record).accepted ==
        std::vector<std::string>{ShardConfigHash(options, record)});  // a new folder: this run's hash only
  const std::string hash = WriteSynthRunFiles(options, record, out);
  CHECK(hash == ShardConfigHash(options, record));
  SynthRunRecord other_objects = record;
  other_objects.obj_ids = {3};
  CHECK(ShardConfigHash(options, other_objects) == hash);
  const auto with_run = [](YAML::Node config, const YAML::Node& run) {
    config["run"] = run;
    return YamlHash(config);
  };
  const auto accepts = [&](const std::string& h) {
    const std::vector<std::string> a = AcceptedShardHashes(out, options, other_objects).accepted;
    return std::find(a.begin(), a.end(), h) != a.end();
  };
  // Hashed with the whole record, as ppc before ShardConfigHash did: known once a shard carries it.
  const std::string whole = with_run(OptionsToYaml(options), RecordToYaml(record));
  CHECK_FALSE(accepts(whole));
  WriteShardWithHash(shards + "/shard_00000.h5", whole);
  CHECK(accepts(whole));
  // Written by a ppc without the `sensor` key (at its default now).
  YAML::Node old_config = OptionsToYaml(options);
  old_config.remove("sensor");
  WriteYamlFile(old_config, out + "/resolved_config.yaml");
  const std::string without_sensor = with_run(YAML::Clone(old_config), RecordToYaml(record));
  WriteShardWithHash(shards + "/shard_00001.h5", without_sensor);
  CHECK(AcceptedShardHashes(out, options, other_objects).changes.empty());
  CHECK(accepts(without_sensor));
  // A run that recognised it writes it into run.yaml, so that the runs after it know it too.
  SynthRunRecord carried = other_objects;
  const std::vector<std::string> known = AcceptedShardHashes(out, options, other_objects).accepted;
  carried.earlier_shard_hashes.assign(known.begin() + 1, known.end());
  WriteSynthRunFiles(options, carried, out);
  CHECK(ShardConfigHash(options, carried) == hash);
  CHECK(LoadConfigYaml(out + "/run.yaml")["earlier_shard_hashes"].size() == 1);
  CHECK(accepts(without_sensor));
  // The record inside resolved_config.yaml, no run.yaml.
  YAML::Node single = YAML::Clone(old_config);
  single["run"] = RecordToYaml(record);
  WriteYamlFile(single, out + "/resolved_config.yaml");
  std::filesystem::remove(out + "/run.yaml");
  WriteShardWithHash(shards + "/shard_00002.h5", YamlHash(single));
  CHECK(accepts(YamlHash(single)));
  // A real difference (another seed, another frame count): this run's hash only, and the keys.
  WriteSynthRunFiles(options, record, out);
  SynthRunRecord reseeded = record;
  reseeded.seed = 10;
  DatagenOptions more = options;
  more.output.frames += 1;
  const ShardHashes h = AcceptedShardHashes(out, more, reseeded);
  CHECK(h.accepted == std::vector<std::string>{ShardConfigHash(more, reseeded)});
  CHECK_THAT(h.changes, Catch::Contains("output.frames") && Catch::Contains("seed: 9 -> 10"));
}

TEST_CASE("Datagen.BadInputNamed", "[datagen]") {
  testing::TempDir dir;
  testing::WriteConvexModelSet(dir.path());
  DatagenArgs args;
  args.config = testing::WriteConfig(dir.File("bad.yaml"), "occlusion: {share: 1.5}\n");
  args.dataset = dir.path();
  args.obj_ids = {1};
  args.out = dir.File("out");
  CHECK_THROWS_WITH(RunDatagen(args), Catch::Contains("bad.yaml") && Catch::Contains("share"));
  args.config = testing::WriteConfig(dir.File("ok.yaml"), kSmallConfig);
  args.obj_ids = {7};
  CHECK_THROWS_WITH(RunDatagen(args), Catch::Contains("--obj 7"));
  args.obj_ids = {1};
  args.config = testing::WriteConfig(dir.File("typo.yaml"), "occlusion: {shares: 0.5}\n");
  CHECK_THROWS_WITH(RunDatagen(args), Catch::Contains("shares"));
}

}  // namespace
}  // namespace ppc
