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
#include "core/synth/datagen_options.h"
#include "core/util/config.h"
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
  args.format = "bop";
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
        const cv::Mat hull = HullMask(meshes[gts[i].obj_id], gts[i].cam_from_model, scene.camera.at(im_id).k, rgb.size());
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
  const Scene& scene = BopDataset(dir.path()).LoadScene("multi", 0);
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
  args.format = "hdf5";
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
  CHECK(testing::RunDatagenExe("--config " + config + " --dataset " + dir.path() + " --obj 1 --seed 10 --out " +
                               dir.File("d")) != 0);
  // Another seed gives other frames.
  REQUIRE(testing::RunDatagenExe("--config " + config + " --dataset " + dir.path() + " --obj 1,3 --seed 10 --out " +
                                 dir.File("e")) == 0);
  CHECK(testing::ReadTree(dir.File("e")).at("obj_000001/shard_00000.h5") != a.at("obj_000001/shard_00000.h5"));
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
