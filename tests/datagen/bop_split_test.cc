// A BOP split written by ppc_datagen, checked against the BOP toolkit's rules from its own files:
// boxes (calc_2d_bbox) from the written masks, the depth images against a fresh render of the
// written poses, visib_fract by calc_gt_info's visibility test, the root files (camera.json, the
// targets), same seed -> same bytes, and the independent Python check tools/check_bop_gt_info.py.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/io/bop/camera.h"
#include "core/io/bop/dataset.h"
#include "core/io/bop/gt_info.h"
#include "core/io/bop/targets.h"
#include "core/io/image.h"
#include "core/io/mesh.h"
#include "core/render/renderer.h"
#include "core/synth/frame_generator.h"
#include "core/util/fs.h"
#include "datagen/datagen_run.h"
#include "tests/datagen/datagen_test_support.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

namespace fs = std::filesystem;

const char* kConfig =
    "camera: {width: 400, height: 300, fx: 500, fy: 500, cx: 199.5, cy: 149.5}\n"
    "placement: {depth_min_mm: 350, depth_max_mm: 500, max_outside_fraction: 0.25}\n"
    "occlusion: {share: 0.8, count: 2, min_visible_px: 200}\n"
    "output: {frames: 12, frames_per_shard: 6, rgb_format: .png, depth_scale: 0.1}\n";

// calc_2d_bbox of a mask's non-zero pixels, written independently of core/io/bop/gt_info.
std::array<int, 4> ReferenceBox(const cv::Mat& mask) {
  std::vector<cv::Point> pts;
  cv::findNonZero(mask, pts);
  if (pts.empty()) return {-1, -1, -1, -1};
  int x0 = pts[0].x, x1 = pts[0].x, y0 = pts[0].y, y1 = pts[0].y;
  for (const cv::Point& p : pts) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

int MaxBoxDifference(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  int d = 0;
  for (int i = 0; i < 4; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// BOP's estimate_visib_mask_gt ("bop19", 15 mm) on distance images, written out for the test.
cv::Mat ReferenceVisib(const cv::Mat& model_mm, const cv::Mat& scene_mm, const Intrinsics& k) {
  cv::Mat visib = cv::Mat::zeros(model_mm.size(), CV_8UC1);
  for (int v = 0; v < model_mm.rows; ++v) {
    for (int u = 0; u < model_mm.cols; ++u) {
      const double m = model_mm.at<float>(v, u), s = scene_mm.at<float>(v, u);
      const double f = std::hypot(std::hypot((u - k.cx) / k.fx, (v - k.cy) / k.fy), 1.0);
      const bool within = static_cast<float>(f * m) - static_cast<float>(f * s) <= 15.f;
      if (m > 0 && (s == 0 || within)) visib.at<uchar>(v, u) = 255;
    }
  }
  return visib;
}

// A float32 .npy file (numpy.load reads it), for the Python check's model depths.
void WriteNpy(const cv::Mat& depth, const std::string& path) {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(depth.rows) + ", " +
                       std::to_string(depth.cols) + "), }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  const uint16_t len = static_cast<uint16_t>(header.size());
  std::string bytes = std::string("\x93NUMPY\x01\x00", 8) + char(len & 0xFF) + char(len >> 8) + header;
  const cv::Mat c = depth.isContinuous() ? depth : depth.clone();
  bytes.append(reinterpret_cast<const char*>(c.data), c.total() * sizeof(float));
  WriteFileAtomic(path, bytes);
}

struct SplitFigures {
  int instances = 0, truncated = 0, max_box_diff = 0, changed_by_tolerance = 0;
  int64_t visib_px = 0, strict_px = 0;  // visible pixels in all: BOP's rule, the strict test
  double max_fract_diff = 0.0, largest_change = 0.0, change_old = 0.0, change_new = 0.0;
};

// The written poses of one image rendered afresh: the whole frame, and each instance alone in one
// batch as ppc_datagen renders them (same requests, so the same pixels).
struct ImageRenders {
  RenderOutput whole;
  std::vector<RenderOutput> alone;
};

// The instance's whole silhouette: the 3x canvas render of calc_gt_info where the object touches the
// image border (then `model_mm` becomes its crop), else the in-image render.
struct Silhouette {
  cv::Mat model_mm, depth_for_npy, full;
  int offset_x = 0, offset_y = 0;
};

Silhouette WholeSilhouette(const RenderOutput& alone,
                           const RenderItem& item,
                           const DatasetCamera& cam,
                           Renderer& wide) {
  Silhouette s{alone.depth, alone.depth, alone.depth > 0};
  if (!TouchesBorder(alone.depth > 0)) return s;
  CameraOptions camera;
  camera.width = cam.width, camera.height = cam.height;
  camera.fx = cam.k.fx, camera.fy = cam.k.fy, camera.cx = cam.k.cx, camera.cy = cam.k.cy;
  s.depth_for_npy = wide.Render(WideRequest(item, camera)).depth;
  s.model_mm = s.depth_for_npy(cv::Rect(cam.width, cam.height, cam.width, cam.height)).clone();
  s.full = s.depth_for_npy > 0;
  s.offset_x = cam.width, s.offset_y = cam.height;
  return s;
}

ImageRenders RenderImage(const std::vector<GtInstance>& gts,
                         const Intrinsics& k,
                         const DatasetCamera& cam,
                         Renderer& renderer) {
  RenderRequest r;
  r.k = k;
  r.width = cam.width;
  r.height = cam.height;
  r.shading = Shading::kPhong;
  r.want_rgb = false;
  r.want_depth = r.want_instance = true;
  std::vector<RenderRequest> solo;
  for (size_t i = 0; i < gts.size(); ++i) {
    r.items.push_back({gts[i].obj_id - 1, gts[i].cam_from_model, static_cast<int>(i) + 1});
    RenderRequest one = r;
    one.items = {r.items.back()};
    solo.push_back(one);
  }
  return {renderer.Render(r), renderer.RenderBatch(solo)};
}

// One instance: masks, boxes and visib_fract against BOP's rules, and the strict test of schema 1.
void CheckInstance(const cv::Mat& mask,
                   const cv::Mat& visib_file,
                   const GtInfo& info,
                   const Silhouette& model,
                   const cv::Mat& scene_mm,
                   const Intrinsics& k,
                   int strict_px,
                   SplitFigures* fig) {
  const cv::Mat visib = ReferenceVisib(model.model_mm, scene_mm, k);
  CHECK(cv::countNonZero(mask != (model.model_mm > 0)) == 0);
  CHECK(cv::countNonZero(visib != visib_file) == 0);
  const int px_all = cv::countNonZero(model.full);
  CHECK(info.px_count_all == px_all);
  // calc_gt_info sets both boxes only for an instance with visible pixels; bbox_obj is not clipped.
  std::array<int, 4> box_obj{{-1, -1, -1, -1}};
  if (cv::countNonZero(visib_file) > 0) {
    box_obj = ReferenceBox(model.full);
    box_obj[0] -= model.offset_x, box_obj[1] -= model.offset_y;
  }
  fig->max_box_diff = std::max({fig->max_box_diff, MaxBoxDifference(info.bbox_obj, box_obj),
                                MaxBoxDifference(info.bbox_visib, ReferenceBox(visib_file))});
  fig->truncated += model.offset_x > 0;
  const double fract = cv::countNonZero(visib) / static_cast<double>(px_all);
  fig->max_fract_diff = std::max(fig->max_fract_diff, std::abs(fract - info.visib_fract));
  const double strict = strict_px / static_cast<double>(px_all);
  fig->visib_px += cv::countNonZero(visib);
  fig->strict_px += strict_px;
  CHECK(fract >= strict - 0.002);
  fig->changed_by_tolerance += fract > strict + 1e-9;
  if (fract - strict > fig->largest_change) {
    fig->largest_change = fract - strict, fig->change_old = strict, fig->change_new = fract;
  }
  ++fig->instances;
}

// Checks one image against fresh renders of its written poses; writes the model depths as .npy.
void CheckImage(const BopDataset& ds,
                const Scene& scene,
                int im_id,
                Renderer* renderers,
                const DatasetCamera& cam,
                const std::string& npy_dir,
                SplitFigures* fig) {
  const auto& gts = scene.gt.at(im_id);
  const CameraInfo& c = scene.camera.at(im_id);
  const ImageRenders renders = RenderImage(gts, c.k, cam, renderers[0]);
  const cv::Mat png = ReadImageGray(ds.DepthPath("test", scene.scene_id, im_id));
  REQUIRE(png.type() == CV_16UC1);
  cv::Mat scene_mm, err;
  png.convertTo(scene_mm, CV_32FC1, c.depth_scale);
  cv::absdiff(scene_mm, renders.whole.depth, err);
  double max_err = 0;
  cv::minMaxLoc(err, nullptr, &max_err, nullptr, nullptr, renders.whole.depth > 0);
  CHECK(max_err <= c.depth_scale / 2 + 1e-3);
  CHECK(cv::countNonZero((png > 0) != (renders.whole.depth > 0)) == 0);  // 0 exactly where nothing was rendered
  for (size_t i = 0; i < gts.size(); ++i) {
    const int g = static_cast<int>(i);
    INFO("scene " << scene.scene_id << " image " << im_id << " instance " << i);
    const Silhouette model =
        WholeSilhouette(renders.alone[i], {gts[i].obj_id - 1, gts[i].cam_from_model, g + 1}, cam, renderers[1]);
    CheckInstance(ReadImageGray(ds.MaskPath("test", scene.scene_id, im_id, g)),
                  ReadImageGray(ds.MaskVisibPath("test", scene.scene_id, im_id, g)), scene.gt_info.at(im_id)[i], model,
                  scene_mm, c.k, cv::countNonZero(renders.whole.instance == g + 1), fig);
    WriteNpy(model.depth_for_npy,
             npy_dir + "/" + SixDigits(scene.scene_id) + "/" + SixDigits(im_id) + "_" + SixDigits(g) + ".npy");
  }
}

DatagenArgs SplitArgs(const testing::TempDir& dir) {
  testing::WriteConvexModelSet(dir.path());
  DatagenArgs args;
  args.config = testing::WriteConfig(dir.File("bop.yaml"), kConfig);
  args.dataset = dir.path();
  args.obj_ids = {1, 2, 3};
  args.out = dir.File("test");
  args.format = SynthFormat::kBop;
  args.seed = 4;
  return args;
}

int RunPythonCheck(const std::string& root, const std::string& npy_dir) {
  const std::string tool = testing::SourceDir() + "/tools/check_bop_gt_info.py";
  return std::system(
      ("/usr/bin/python3 " + tool + " --dataset " + root + " --split test --model-depth " + npy_dir).c_str());
}

TEST_CASE("BopSplit.AsBopToolkitComputesIt", "[datagen]") {
  testing::TempDir dir;
  REQUIRE(RunDatagen(SplitArgs(dir)).frames == 12);
  const BopDataset ds(dir.path());
  // Root files as BOP keeps them; nothing inside the split.
  CHECK(ds.TargetsPath("test") == dir.File("test_targets_bop19.json"));
  // One target per frame (the first instance), unless it is less than 10 % visible (BOP's rule).
  std::vector<Target> expected;
  for (int scene_id : ds.SceneIds("test")) {
    const Scene& scene = ds.LoadScene("test", scene_id);
    for (const auto& [im_id, gts] : scene.gt) {
      if (scene.gt_info.at(im_id)[0].visib_fract >= 0.1) expected.push_back({scene_id, im_id, gts[0].obj_id, 1});
    }
  }
  const std::vector<Target> targets = ReadTargets(ds.TargetsPath("test"));
  REQUIRE(targets.size() == expected.size());
  for (size_t i = 0; i < targets.size(); ++i) {
    CHECK((targets[i].scene_id == expected[i].scene_id && targets[i].im_id == expected[i].im_id &&
           targets[i].obj_id == expected[i].obj_id && targets[i].inst_count == 1));
  }
  std::printf("BopSplit: %zu of 12 frames' targets at least 10 %% visible\n", targets.size());
  CHECK_FALSE(fs::exists(dir.File("test/test_targets_bop19.json")));
  const DatasetCamera cam = ReadDatasetCamera(ds.CameraPath());
  CHECK((cam.width == 400 && cam.height == 300 && cam.k.fx == 500 && cam.k.cy == 149.5 && cam.depth_scale == 0.1));

  CameraOptions camera;
  camera.width = cam.width, camera.height = cam.height;
  Renderer renderers[2] = {Renderer(), Renderer(WideRendererOptions(RendererOptions(), camera))};
  for (int id : {1, 2, 3}) {
    for (Renderer& r : renderers) r.AddMesh(LoadMesh(ds.ModelPath(id)));
  }
  SplitFigures fig;
  for (int scene_id : ds.SceneIds("test")) {
    const Scene& scene = ds.LoadScene("test", scene_id);
    for (const auto& [im_id, gts] : scene.gt) {
      CHECK(scene.camera.at(im_id).depth_scale == 0.1);
      CheckImage(ds, scene, im_id, renderers, cam, dir.File("npy"), &fig);
    }
  }
  std::printf(
      "BopSplit: %d instances (%d truncated), max box difference to calc_2d_bbox %d px, "
      "max |visib_fract - BOP rule| %.6f, %d instances more visible than by the strict test "
      "(largest: %.3f -> %.3f), visible px %lld vs %lld\n",
      fig.instances, fig.truncated, fig.max_box_diff, fig.max_fract_diff, fig.changed_by_tolerance, fig.change_old,
      fig.change_new, static_cast<long long>(fig.visib_px), static_cast<long long>(fig.strict_px));
  CHECK(fig.instances > 20);
  CHECK(fig.truncated > 0);  // objects cut by the border: whole silhouette from the 3x canvas
  CHECK(fig.max_box_diff == 0);
  CHECK(fig.max_fract_diff <= 0.01);
  CHECK(fig.changed_by_tolerance > 0);  // contacts within 15 mm count as visible now

  // The independent Python check passes, and fails on a box one pixel wider (the old definition).
  CHECK(RunPythonCheck(dir.path(), dir.File("npy")) == 0);
  Scene tampered = ds.LoadScene("test", 0);
  tampered.gt_info.begin()->second[0].bbox_obj[2] += 1;
  WriteSceneGtInfo(tampered, dir.File("test/000000/scene_gt_info.json"));
  CHECK(RunPythonCheck(dir.path(), dir.File("npy")) != 0);
}

TEST_CASE("BopSplit.SameSeedSameBytes", "[datagen]") {
  testing::TempDir a, b;
  for (const testing::TempDir* dir : {&a, &b}) {
    DatagenArgs args = SplitArgs(*dir);
    args.frames = 4;
    RunDatagen(args);
  }
  const auto tree = testing::ReadTree(a.File("test"));
  CHECK(tree.count("000000/depth/000001.png") == 1);
  CHECK(tree == testing::ReadTree(b.File("test")));
  CHECK(ReadFile(a.File("camera.json")) == ReadFile(b.File("camera.json")));
  CHECK(ReadFile(a.File("test_targets_bop19.json")) == ReadFile(b.File("test_targets_bop19.json")));
}

TEST_CASE("BopSplit.RootCameraConflictNamed", "[datagen]") {
  testing::TempDir dir;
  DatagenArgs args = SplitArgs(dir);
  DatasetCamera other;
  other.k = Intrinsics{600, 600, 199.5, 149.5};
  other.width = 400;
  other.height = 300;
  WriteDatasetCamera(other, dir.File("camera.json"));
  args.out = dir.File("synth");
  args.frames = 1;
  CHECK_THROWS_WITH(RunDatagen(args), Catch::Contains(dir.File("camera.json")) && Catch::Contains("'fx'"));
  CHECK_FALSE(fs::exists(dir.File("synth/000000")));
}

}  // namespace
}  // namespace ppc
