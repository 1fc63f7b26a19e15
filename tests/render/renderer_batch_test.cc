#include <catch2/catch.hpp>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "core/geometry/so3.h"
#include "core/geometry/zoom_in.h"
#include "core/render/primitive_meshes.h"
#include "core/render/renderer.h"
#include "tests/render/render_test_util.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

const Intrinsics kCam{572.4, 573.6, 325.3, 242.0};

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         (a.empty() || std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0);
}

bool SameOutput(const RenderOutput& a, const RenderOutput& b) {
  return SameBytes(a.rgb, b.rgb) && SameBytes(a.depth, b.depth) && SameBytes(a.instance, b.instance);
}

// Requests of varied sizes, outputs and shadings showing two colourful spheres.
std::vector<RenderRequest> MakeRequests(const std::string& seed_name, int count) {
  Rng rng = testing::SeededRng(seed_name);
  std::vector<RenderRequest> requests;
  for (int i = 0; i < count; ++i) {
    RenderRequest r;
    r.width = 64 + 32 * (i % 5);
    r.height = 48 + 16 * (i % 3);
    r.k = Intrinsics{300, 300, r.width / 2.0, r.height / 2.0};
    r.items = {{0, Rigid3d(RandomRotation(rng), Eigen::Vector3d(Uniform(rng, -30, 30), 0, Uniform(rng, 400, 600))), 1},
               {1, Rigid3d(RandomRotation(rng), Eigen::Vector3d(40, 20, Uniform(rng, 450, 650))), 2}};
    r.shading = i % 2 ? Shading::kPhong : Shading::kLambertian;
    r.phong.light_in_cam = Eigen::Vector3f(100.f * i, -50, 0);
    r.want_rgb = i % 4 != 1;
    r.want_depth = i % 3 == 0;
    r.want_instance = i % 2 == 0;
    requests.push_back(r);
  }
  return requests;
}

void AddTestMeshes(Renderer& renderer) {
  renderer.AddMesh(MakeGeodesicSphere(12, 60.0, Eigen::Vector3f(-1, -1, -1)));
  renderer.AddMesh(MakeGeodesicSphere(8, 40.0, Eigen::Vector3f(0.2f, 0.8f, 0.4f)));
}

TEST_CASE("Renderer.BatchEqualsSingleRenders", "[render]") {
  RendererOptions options;
  options.max_width = options.max_height = 256;
  options.atlas_max_pixels = 256 * 256;  // forces several atlas chunks
  Renderer renderer(options);
  AddTestMeshes(renderer);
  const std::vector<RenderRequest> requests = MakeRequests("Renderer.BatchEqualsSingleRenders", 13);
  const std::vector<RenderOutput> batch = renderer.RenderBatch(requests);
  REQUIRE(batch.size() == requests.size());
  for (size_t i = 0; i < requests.size(); ++i) {
    INFO("request " << i);
    const RenderOutput single = renderer.Render(requests[i]);
    // The atlas offsets change float rounding in the viewport transform, so a few edge fragments may
    // differ by rounding; the rest is identical.
    const int budget = std::max(1, static_cast<int>(0.005 * requests[i].width * requests[i].height));
    if (requests[i].want_rgb) {
      CHECK(testing::CountDifferentPixels(batch[i].rgb, single.rgb) <= budget);
      CHECK(cv::norm(batch[i].rgb, single.rgb, cv::NORM_INF) <= 8);
    }
    if (requests[i].want_depth) {  // interpolated z differs by float rounding (~1e-4 mm)
      cv::Mat diff;
      cv::absdiff(batch[i].depth, single.depth, diff);
      CHECK(cv::countNonZero(diff > 0.01) <= budget);
    }
    if (requests[i].want_instance) CHECK(testing::CountDifferentPixels(batch[i].instance, single.instance) <= budget);
    CHECK(batch[i].rgb.empty() == !requests[i].want_rgb);
    CHECK(batch[i].depth.empty() == !requests[i].want_depth);
    CHECK(batch[i].instance.empty() == !requests[i].want_instance);
    if (requests[i].want_instance) CHECK(cv::countNonZero(batch[i].instance) > 100);
  }
  CHECK(renderer.RenderBatch({}).empty());
}

TEST_CASE("Renderer.ThreadsWithOwnRenderersMatchOneThread", "[render]") {
  const std::vector<RenderRequest> requests = MakeRequests("Renderer.ThreadsWithOwnRenderersMatchOneThread", 8);
  Renderer reference_renderer;
  AddTestMeshes(reference_renderer);
  std::vector<RenderOutput> reference;
  for (const RenderRequest& r : requests) reference.push_back(reference_renderer.Render(r));
  // A Renderer made here and used in a worker thread, and one made in its worker thread.
  Renderer moved_renderer;
  AddTestMeshes(moved_renderer);
  std::vector<std::vector<RenderOutput>> results(2);
  std::vector<std::string> errors(2);
  auto work = [&](int t, Renderer* renderer) {
    try {
      std::unique_ptr<Renderer> own;
      if (renderer == nullptr) {
        own = std::make_unique<Renderer>();
        AddTestMeshes(*own);
        renderer = own.get();
      }
      for (int repeat = 0; repeat < 3; ++repeat) {  // interleave with the other thread
        results[t].clear();
        for (const RenderRequest& r : requests) results[t].push_back(renderer->Render(r));
      }
    } catch (const std::exception& e) {
      errors[t] = e.what();
    }
  };
  std::thread a(work, 0, &moved_renderer), b(work, 1, nullptr);
  a.join();
  b.join();
  for (int t = 0; t < 2; ++t) {
    INFO("thread " << t);
    REQUIRE(errors[t].empty());
    REQUIRE(results[t].size() == requests.size());
    for (size_t i = 0; i < requests.size(); ++i) CHECK(SameOutput(results[t][i], reference[i]));
  }
  // After the worker returned, the Renderer is usable from this thread again.
  CHECK(SameOutput(moved_renderer.Render(requests[0]), reference[0]));
}

TEST_CASE("Renderer.PatchIntrinsicsEqualWarpedFullFrame", "[render]") {
  Renderer renderer;
  renderer.AddMesh(MakeGeodesicSphere(24, 50.0, Eigen::Vector3f(-1, -1, -1)));  // smooth colours
  Rng rng = testing::SeededRng("Renderer.PatchIntrinsicsEqualWarpedFullFrame");
  for (int trial = 0; trial < 3; ++trial) {
    const Rigid3d pose(RandomRotation(rng),
                       Eigen::Vector3d(Uniform(rng, -150, 150), Uniform(rng, -100, 100), Uniform(rng, 600, 900)));
    RenderRequest full;
    full.items = {{0, pose, 1}};
    full.k = kCam;
    full.width = 640;
    full.height = 480;
    full.want_instance = true;
    const RenderOutput frame = renderer.Render(full);
    const ZoomWindow window = ComputeZoomWindow(kCam, pose, 100.0, 1.2);
    const int n = static_cast<int>(std::round(window.side_px));  // about 1 patch pixel per image pixel
    RenderRequest patch = full;
    patch.k = PatchIntrinsics(kCam, window, n);
    patch.width = patch.height = n;
    const RenderOutput direct = renderer.Render(patch);
    const cv::Mat warped_rgb = WarpToPatch(frame.rgb, window, n);
    const cv::Mat warped_instance = WarpToPatch(frame.instance, window, n, cv::INTER_NEAREST);
    INFO("trial " << trial << ", patch " << n);
    CHECK(testing::MaskIoU(direct.instance, warped_instance) >= 0.97);
    // Colours agree inside both silhouettes, eroded by a pixel (resampling blurs the boundary).
    cv::Mat inside = (direct.instance != 0) & (warped_instance != 0);
    cv::erode(inside, inside, cv::Mat());
    cv::Mat diff;
    cv::absdiff(direct.rgb, warped_rgb, diff);
    const cv::Scalar mean_diff = cv::mean(diff, inside);
    for (int c = 0; c < 3; ++c) CHECK(mean_diff[c] < 2.0);
  }
}

}  // namespace
}  // namespace ppc
