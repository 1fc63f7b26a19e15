// The Phong twin of a BOP split (ppc_datagen --format bop --like, datagen/bop_twin.h), on a source
// split written by ppc_datagen's BOP writer and edited by the test (one scene at another image size
// and K, so that both must come from each image), and on the shipped photorealistic split: the same
// poses, sizes, K and targets; masks that fit the projected models; gt_info that follows from the
// masks and the depth; no objects beyond the split's own; other rgb; same seed -> same bytes; a
// finished scene is not rewritten; usage errors and errors that name the file and the record.
#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>

#include "core/io/bop/camera.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/gt_info.h"
#include "core/io/bop/targets.h"
#include "core/io/image.h"
#include "core/io/mesh.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "datagen/datagen_run.h"
#include "tests/datagen/datagen_test_support.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

namespace fs = std::filesystem;

const char* kSourceConfig =
    "camera: {width: 400, height: 300, fx: 500, fy: 500, cx: 199.5, cy: 149.5}\n"
    "placement: {depth_min_mm: 350, depth_max_mm: 500, max_outside_fraction: 0.0}\n"
    "occlusion: {share: 0.5, count: 1, min_visible_px: 200}\n"
    "output: {frames: 6, frames_per_shard: 3, rgb_format: .png, targets_per_frame: 2}\n";
// The twin's profile: another camera (unused: each image's comes from the source), occluders in
// every frame (never placed by --like), HSV noise.
const char* kTwinConfig =
    "camera: {width: 640, height: 480, fx: 572, fy: 573, cx: 325, cy: 242}\n"
    "occlusion: {share: 1.0, count: 2}\n"
    "hsv_noise: {enabled: true}\n"
    "output: {rgb_format: .png}\n";

// Writes ROOT/test (2 scenes x 3 images, 2 targets + occluders per image) and shrinks scene 1 to
// 320 x 240 with its own K (the rgb files and scene_camera.json); returns the twin's arguments.
DatagenArgs MakeSource(const testing::TempDir& dir) {
  testing::WriteConvexModelSet(dir.path());
  DatagenArgs source;
  source.config = testing::WriteConfig(dir.File("source.yaml"), kSourceConfig);
  source.dataset = dir.path();
  source.obj_ids = {1, 2, 3};
  source.out = dir.File("test");
  source.format = SynthFormat::kBop;
  source.seed = 3;
  REQUIRE(RunDatagen(source).frames == 6);
  Scene scene = ReadScene(dir.File("test/000001"), 1);
  for (auto& [im_id, camera] : scene.camera) {
    camera.k = Intrinsics{400, 410, 159.5, 119.5};
    const std::string rgb = dir.File("test/000001/rgb/" + SixDigits(im_id) + ".png");
    WriteImage(cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 90, 90)), rgb);
  }
  WriteSceneCamera(scene, dir.File("test/000001/scene_camera.json"));
  DatagenArgs twin;
  twin.config = testing::WriteConfig(dir.File("twin.yaml"), kTwinConfig);
  twin.dataset = dir.path();
  twin.like = dir.File("test");
  twin.out = dir.File("twin/test_phong");
  twin.format = SynthFormat::kBop;
  twin.seed = 5;
  return twin;
}

// The extremes of the model's vertices projected with `k` under `pose`: x0, y0, x1, y1 (px). For
// the test's convex models they bound the silhouette; pixel centres are at integer coordinates.
std::array<double, 4> ProjectedExtremes(const Mesh& mesh, const Rigid3d& pose, const Intrinsics& k) {
  const Eigen::Matrix3Xd in_cam = (pose.rotation * mesh.vertices.cast<double>()).colwise() + pose.translation;
  const Eigen::Matrix2Xd uv = ProjectPoints(k, in_cam);
  const Eigen::Vector2d lo = uv.rowwise().minCoeff(), hi = uv.rowwise().maxCoeff();
  return {lo.x(), lo.y(), hi.x(), hi.y()};
}

// The largest difference between the edges of a BOP box [x, y, w, h] and the pixels of the
// extremes (rounded), px.
int EdgeDistance(const std::array<int, 4>& box, const std::array<double, 4>& extremes) {
  const int edges[4] = {box[0], box[1], box[0] + box[2], box[1] + box[3]};
  int d = 0;
  for (int i = 0; i < 4; ++i) d = std::max(d, std::abs(edges[i] - static_cast<int>(std::lround(extremes[i]))));
  return d;
}

int MaxDifference(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  int d = 0;
  for (int i = 0; i < 4; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

struct TwinFigures {
  int images = 0, instances = 0, truncated = 0;
  int max_projected_box_diff = 0;  // px
  double mean_rgb_diff = 0.0;      // mean |twin - source| over all rgb values, 0..255
};

// One instance of the twin: its mask against the projected model, its gt_info against its masks
// and the frame's depth image.
void CheckInstance(const cv::Mat& mask,
                   const cv::Mat& visib,
                   const cv::Mat& depth,
                   const GtInfo& info,
                   const std::array<double, 4>& projected,
                   TwinFigures* fig) {
  // An occluder of the source cut by the border: bbox_obj and px_count_all are its whole
  // silhouette's (calc_gt_info's 3x canvas), the mask its part in the image.
  const bool truncated = TouchesBorder(mask);
  const int d = EdgeDistance(info.bbox_obj, projected);
  fig->max_projected_box_diff = std::max(fig->max_projected_box_diff, d);
  fig->truncated += truncated;
  CHECK(d <= 1);
  CHECK(info.bbox_visib == BopBox(visib));
  if (truncated) {
    CHECK(info.px_count_all >= cv::countNonZero(mask));
  } else {
    CHECK(info.bbox_obj == BopBox(mask));
    CHECK(info.px_count_all == cv::countNonZero(mask));
  }
  CHECK(info.px_count_visib == cv::countNonZero(visib));
  CHECK(info.px_count_valid == cv::countNonZero(mask & (depth > 0)));
  CHECK(info.visib_fract == Approx(info.px_count_visib / static_cast<double>(info.px_count_all)));
  CHECK(cv::countNonZero(visib & ~mask) == 0);
  ++fig->instances;
}

// One image of the twin against its source image and its own files.
void CheckImage(const BopDataset& src,
                const BopDataset& twin,
                int scene_id,
                int im_id,
                const std::string& split,
                TwinFigures* fig) {
  const Scene& s = src.LoadScene("test", scene_id);
  const Scene& t = twin.LoadScene(split, scene_id);
  INFO("scene " << scene_id << " image " << im_id);
  const auto& gts = t.gt.at(im_id);
  const cv::Mat src_rgb = ReadImageRgb(src.RgbPath("test", scene_id, im_id));
  const cv::Mat rgb = ReadImageRgb(twin.RgbPath(split, scene_id, im_id));
  REQUIRE(rgb.size() == src_rgb.size());
  const Intrinsics& k = t.camera.at(im_id).k;
  const Intrinsics& src_k = s.camera.at(im_id).k;
  CHECK((k.fx == src_k.fx && k.fy == src_k.fy && k.cx == src_k.cx && k.cy == src_k.cy));
  fig->mean_rgb_diff += cv::norm(rgb, src_rgb, cv::NORM_L1) / static_cast<double>(rgb.total() * 3);
  const cv::Mat depth = ReadImageGray(twin.DepthPath(split, scene_id, im_id));
  cv::Mat any_mask = cv::Mat::zeros(rgb.size(), CV_8UC1), any_visib = any_mask.clone();
  for (int i = 0; i < static_cast<int>(gts.size()); ++i) {
    INFO("instance " << i);
    const cv::Mat mask = ReadImageGray(twin.MaskPath(split, scene_id, im_id, i));
    const cv::Mat visib = ReadImageGray(twin.MaskVisibPath(split, scene_id, im_id, i));
    const Mesh mesh = LoadMesh(twin.ModelPath(gts[i].obj_id));
    CheckInstance(mask, visib, depth, t.gt_info.at(im_id)[i], ProjectedExtremes(mesh, gts[i].cam_from_model, k), fig);
    any_mask |= mask;
    any_visib |= visib;
  }
  // Nothing but the split's instances: the depth covers exactly their silhouettes, each pixel of
  // them is some instance's visible pixel.
  CHECK(cv::countNonZero((depth > 0) != any_mask) == 0);
  CHECK(cv::countNonZero(any_visib != any_mask) == 0);
  ++fig->images;
}

TEST_CASE("BopTwin.SameInstancesOtherPixels", "[datagen]") {
  testing::TempDir dir;
  const DatagenArgs args = MakeSource(dir);
  const DatagenSummary summary = RunDatagen(args);
  CHECK((summary.frames == 6 && summary.shards_built == 2 && summary.occluded_frames == 0));
  testing::WriteConvexModelSet(dir.File("twin"));  // the same models, for BopDataset
  const BopDataset src(dir.path()), twin(dir.File("twin"));
  REQUIRE(twin.SceneIds("test_phong") == src.SceneIds("test"));
  TwinFigures fig;
  for (int scene_id : src.SceneIds("test")) {
    const Scene& s = src.LoadScene("test", scene_id);
    const Scene& t = twin.LoadScene("test_phong", scene_id);
    REQUIRE(t.gt.size() == s.gt.size());
    for (const auto& [im_id, gts] : s.gt) {
      const auto& twin_gts = t.gt.at(im_id);
      REQUIRE(twin_gts.size() == gts.size());
      for (size_t i = 0; i < gts.size(); ++i) {
        CHECK(twin_gts[i].obj_id == gts[i].obj_id);
        CHECK(twin_gts[i].cam_from_model.rotation == gts[i].cam_from_model.rotation);
        CHECK(twin_gts[i].cam_from_model.translation == gts[i].cam_from_model.translation);
      }
      CheckImage(src, twin, scene_id, im_id, "test_phong", &fig);
    }
  }
  fig.mean_rgb_diff /= fig.images;
  std::printf(
      "BopTwin: %d images, %d instances (%d truncated), max |box edge - projected model| %d px, "
      "mean |rgb diff| %.1f\n",
      fig.images, fig.instances, fig.truncated, fig.max_projected_box_diff, fig.mean_rgb_diff);
  CHECK(fig.instances >= 12);  // 2 targets + 1 occluder in half the source frames
  CHECK(fig.mean_rgb_diff > 10.0);
  // Root files: the source's camera and the source's targets, under the twin split's name.
  CHECK(ReadFile(dir.File("twin/camera.json")) == ReadFile(dir.File("camera.json")));
  const auto src_targets = ReadTargets(dir.File("test_targets_bop19.json"));
  const auto twin_targets = ReadTargets(dir.File("twin/test_phong_targets_bop19.json"));
  REQUIRE(twin_targets.size() == src_targets.size());
  for (size_t i = 0; i < src_targets.size(); ++i) {
    CHECK((twin_targets[i].scene_id == src_targets[i].scene_id && twin_targets[i].im_id == src_targets[i].im_id &&
           twin_targets[i].obj_id == src_targets[i].obj_id && twin_targets[i].inst_count == src_targets[i].inst_count));
  }
}

TEST_CASE("BopTwin.SameSeedSameBytesAndResumable", "[datagen]") {
  testing::TempDir dir;
  DatagenArgs args = MakeSource(dir);
  RunDatagen(args);
  const auto first = testing::ReadTree(args.out);
  args.out = dir.File("twin/again");
  RunDatagen(args);
  auto second = testing::ReadTree(args.out);
  second.erase("resolved_config.yaml");  // names its --out
  auto first_files = first;
  first_files.erase("resolved_config.yaml");
  CHECK(second == first_files);
  CHECK(second.count("000001/rgb/000002.png") == 1);
  // Killed after 4 images (scene 0 finished, scene 1 half-built in a temporary folder), then run
  // again: scene 0 is not rewritten, scene 1 is rebuilt, the whole equals the uninterrupted run.
  const std::string killed = dir.File("twin/killed");
  const std::string exe_args = "--config " + args.config + " --dataset " + dir.path() + " --format bop --like " +
                               args.like + " --seed 5 --out " + killed;
  CHECK(testing::RunDatagenExe(exe_args, "PPC_DATAGEN_ABORT_AFTER_FRAMES=4") == 75);
  REQUIRE(fs::exists(killed + "/000000/scene_gt.json"));
  CHECK_FALSE(fs::exists(killed + "/000001"));
  const auto finished_at = fs::last_write_time(killed + "/000000/rgb/000000.png");
  REQUIRE(testing::RunDatagenExe(exe_args) == 0);
  CHECK(fs::last_write_time(killed + "/000000/rgb/000000.png") == finished_at);
  auto resumed = testing::ReadTree(killed);
  resumed.erase("resolved_config.yaml");
  CHECK(resumed == first_files);
  // Another seed: the same annotations of the poses, other pixels.
  args.out = dir.File("twin/seed6");
  args.seed = 6;
  RunDatagen(args);
  const auto other = testing::ReadTree(args.out);
  CHECK(other.at("000000/scene_gt.json") == first.at("000000/scene_gt.json"));
  CHECK(other.at("000000/rgb/000000.png") != first.at("000000/rgb/000000.png"));
}

TEST_CASE("BopTwin.UsageAndInputErrors", "[datagen]") {
  testing::TempDir dir;
  DatagenArgs args = MakeSource(dir);
  for (auto edit : std::vector<std::function<void(DatagenArgs*)>>{
           [](DatagenArgs* a) { a->format = SynthFormat::kHdf5; }, [](DatagenArgs* a) { a->frames = 4; },
           [](DatagenArgs* a) { a->num_shards = 2; }, [](DatagenArgs* a) { a->obj_ids = {1}; }}) {
    DatagenArgs bad = args;
    edit(&bad);
    CHECK_THROWS_AS(RunDatagen(bad), UsageError);
  }
  CHECK(testing::RunDatagenExe("--config " + args.config + " --dataset " + dir.path() + " --format hdf5 --like " +
                               args.like + " --out " + dir.File("x")) == 2);
  // A target the split does not have (one instance more than the image holds): named likewise.
  const std::string targets_path = dir.File("test_targets_bop19.json");
  const std::string targets_bytes = ReadFile(targets_path);
  std::vector<Target> targets = ReadTargets(targets_path);
  targets[1].inst_count += 1;
  WriteTargets(targets, targets_path);
  CHECK_THROWS_WITH(RunDatagen(args), Catch::Contains(targets_path) && Catch::Contains("record 1") &&
                                          Catch::Contains("inst_count " + std::to_string(targets[1].inst_count)));
  WriteFileAtomic(targets_path, targets_bytes);
  // An object the models do not have: the file and the record are named, nothing is written.
  Scene scene = ReadScene(dir.File("test/000001"), 1);
  scene.gt.at(2)[1].obj_id = 9;
  WriteSceneGt(scene, dir.File("test/000001/scene_gt.json"));
  CHECK_THROWS_WITH(RunDatagen(args), Catch::Contains(dir.File("test/000001/scene_gt.json")) &&
                                          Catch::Contains("image 2, instance 1") && Catch::Contains("obj_id"));
  CHECK_FALSE(fs::exists(args.out));
}

// The shipped photorealistic split (tests/photoreal/data): same annotations, masks of ppc's
// renderer that give the Blender split's boxes of unoccluded instances within 1 px.
TEST_CASE("BopTwin.PhotorealSplit", "[datagen]") {
  testing::TempDir dir;
  const std::string data = testing::SourceDir() + "/tests/photoreal/data";
  DatagenArgs args;
  args.config = testing::SourceDir() + "/configs/datagen/demo.yaml";
  args.dataset = data;
  args.like = data + "/test_photoreal";
  args.out = dir.File("test_photoreal_phong");
  args.format = SynthFormat::kBop;
  CHECK(RunDatagen(args).frames == 8);
  const BopDataset src(data);
  int instances = 0, max_box_diff = 0;
  for (int scene_id : src.SceneIds("test_photoreal")) {
    const Scene& s = src.LoadScene("test_photoreal", scene_id);
    const Scene t = ReadScene(dir.File("test_photoreal_phong/" + SixDigits(scene_id)), scene_id);
    for (const auto& [im_id, gts] : s.gt) {
      for (size_t i = 0; i < gts.size(); ++i) {
        CHECK(t.gt.at(im_id)[i].cam_from_model.rotation == gts[i].cam_from_model.rotation);
        const GtInfo& a = s.gt_info.at(im_id)[i];
        if (a.visib_fract < 1.0) continue;  // the Blender scene's unannotated occluders are not in the twin
        max_box_diff = std::max(max_box_diff, MaxDifference(a.bbox_obj, t.gt_info.at(im_id)[i].bbox_obj));
        ++instances;
      }
    }
  }
  std::printf("BopTwin.PhotorealSplit: %d unoccluded instances, max bbox_obj difference %d px\n", instances,
              max_box_diff);
  CHECK(instances >= 25);
  CHECK(max_box_diff <= 1);
  CHECK(ReadTargets(dir.File("test_photoreal_phong_targets_bop19.json")).size() ==
        ReadTargets(data + "/test_targets_bop19.json").size());
}

}  // namespace
}  // namespace ppc
