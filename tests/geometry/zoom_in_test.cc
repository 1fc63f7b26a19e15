#include "core/geometry/zoom_in.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "core/geometry/reprojection.h"
#include "core/geometry/so3.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

const Intrinsics kCam{572.4, 573.6, 325.3, 242.0};

TEST_CASE("ZoomIn.WindowClosedForm", "[geometry]") {
  const Rigid3d pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(50, -20, 800));
  const ZoomWindow w = ComputeZoomWindow(kCam, pose, 100.0, 1.2);
  CHECK(w.center_px.x() == Approx(572.4 * 50 / 800 + 325.3));
  CHECK(w.center_px.y() == Approx(573.6 * -20 / 800 + 242.0));
  CHECK(w.side_px == Approx(1.2 * 100 * 0.5 * (572.4 + 573.6) / 800));
  // The object centre lands on the patch centre.
  const Intrinsics pk = PatchIntrinsics(kCam, w, 128);
  const Eigen::Vector2d c = pk.Project(pose.translation);
  CHECK(c.x() == Approx(63.5));
  CHECK(c.y() == Approx(63.5));
  REQUIRE_THROWS_WITH(
      ComputeZoomWindow(kCam, Rigid3d(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, -5)), 100, 1.2),
      Catch::Contains("not in front of the camera"));
}

TEST_CASE("ZoomIn.PatchOfPointLandsWherePatchIntrinsicsSay", "[geometry]") {
  Rng rng = testing::SeededRng("ZoomIn.PatchOfPointLandsWherePatchIntrinsicsSay");
  for (int trial = 0; trial < 20; ++trial) {
    const Rigid3d pose(RandomRotation(rng),
                       Eigen::Vector3d(Uniform(rng, -80, 80), Uniform(rng, -60, 60), Uniform(rng, 500, 1200)));
    const int n = 96;
    const ZoomWindow w = ComputeZoomWindow(kCam, pose, 120.0, 1.2);
    const Intrinsics pk = PatchIntrinsics(kCam, w, n);
    // A point of the model, drawn as a small Gaussian blob in the full image...
    const Eigen::Vector3d p = pose * Eigen::Vector3d(Uniform(rng, -30, 30), Uniform(rng, -30, 30), 0);
    const Eigen::Vector2d uv = kCam.Project(p);
    cv::Mat image(480, 640, CV_32F, cv::Scalar(0));
    for (int y = 0; y < 480; ++y)
      for (int x = 0; x < 640; ++x) {
        const double d2 = (x - uv.x()) * (x - uv.x()) + (y - uv.y()) * (y - uv.y());
        image.at<float>(y, x) = static_cast<float>(std::exp(-d2 / (2 * 3.0 * 3.0)));
      }
    // ...has its centroid in the warped patch where K_patch projects the point.
    const cv::Mat patch = WarpToPatch(image, w, n);
    const cv::Moments m = cv::moments(patch);
    const Eigen::Vector2d expected = pk.Project(p);
    if (expected.x() < 10 || expected.y() < 10 || expected.x() > n - 10 || expected.y() > n - 10) continue;
    CHECK(m.m10 / m.m00 == Approx(expected.x()).margin(0.05));
    CHECK(m.m01 / m.m00 == Approx(expected.y()).margin(0.05));
    CHECK((w.FromPatch(w.ToPatch(uv, n), n) - uv).norm() < 1e-9);
  }
}

TEST_CASE("ZoomIn.ZeroOutsideFrame", "[geometry]") {
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(200, 100, 50));
  ZoomWindow w;
  w.center_px = {0, 0};
  w.side_px = 100;
  const cv::Mat patch = WarpToPatch(image, w, 64);
  CHECK(patch.at<cv::Vec3b>(5, 5) == cv::Vec3b(0, 0, 0));
  CHECK(patch.at<cv::Vec3b>(50, 50) == cv::Vec3b(200, 100, 50));
}

TEST_CASE("Reprojection.ClosedForm", "[geometry]") {
  Eigen::Matrix3Xd pts(3, 2);
  pts << 10, -10, 0, 0, 0, 0;
  const Rigid3d gt(Eigen::Matrix3d::Identity(), {0, 0, 1000});
  Rigid3d est = gt;
  est.translation.x() += 5;  // 5 mm lateral at 1 m
  const Intrinsics k{1000, 1000, 320, 240};
  CHECK(MeanReprojectionErrorPx(k, pts, est, gt) == Approx(5.0));
  // In a 512 patch of a 100 mm object at 1 m: window 120 px, scale 512/120 at the estimate's depth.
  CHECK(PatchReprojectionErrorPx(k, pts, 100, 1.2, 512, est, gt) == Approx(5.0 * 512 / 120.0));
}

}  // namespace
}  // namespace ppc
