#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "core/render/renderer.h"
#include "core/util/rng.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

TEST_CASE("ProjectionFromIntrinsics.PixelCentresAndDepthRange", "[render]") {
  const Intrinsics k{572.4, 573.6, 325.3, 242.0};
  const int w = 640, h = 480;
  const float n = 50.f, f = 3000.f;
  const Eigen::Matrix4f p = ProjectionFromIntrinsics(k, w, h, n, f);
  Rng rng = testing::SeededRng("ProjectionFromIntrinsics.PixelCentresAndDepthRange");
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d x(Uniform(rng, -300, 300), Uniform(rng, -200, 200), Uniform(rng, n, f));
    const Eigen::Vector4d clip = p.cast<double>() * x.homogeneous();
    CHECK(clip.w() == Approx(x.z()).epsilon(1e-6));
    const Eigen::Vector2d uv = k.Project(x);
    // OpenCV pixel u (centres at integers) covers GL window x in [u, u + 1]; row v (0 at the top)
    // is GL window row h - 1 - v.
    CHECK(clip.x() / clip.w() == Approx(2 * (uv.x() + 0.5) / w - 1).margin(1e-5));
    CHECK(clip.y() / clip.w() == Approx(1 - 2 * (uv.y() + 0.5) / h).margin(1e-5));
    const double z_ndc = clip.z() / clip.w();
    CHECK(z_ndc >= -1.0 - 1e-5);
    CHECK(z_ndc <= 1.0 + 1e-5);
  }
  const Eigen::Vector4f near_clip = p * Eigen::Vector4f(10, -20, n, 1);
  const Eigen::Vector4f far_clip = p * Eigen::Vector4f(10, -20, f, 1);
  CHECK(near_clip.z() / near_clip.w() == Approx(-1.0).margin(1e-5));
  CHECK(far_clip.z() / far_clip.w() == Approx(1.0).margin(1e-5));
  // The principal point lands at the image centre's GL coordinate only when cx = (w - 1) / 2.
  const Eigen::Matrix4f centred = ProjectionFromIntrinsics(Intrinsics{500, 500, 319.5, 239.5}, w, h, n, f);
  const Eigen::Vector4f axis = centred * Eigen::Vector4f(0, 0, 1000, 1);
  CHECK(axis.x() / axis.w() == Approx(0.0).margin(1e-6));
  CHECK(axis.y() / axis.w() == Approx(0.0).margin(1e-6));
}

TEST_CASE("ProjectionFromIntrinsics.RejectsBadArguments", "[render]") {
  const Intrinsics k{500, 500, 320, 240};
  REQUIRE_THROWS_WITH(ProjectionFromIntrinsics(k, 0, 480, 10, 100), Catch::Contains("width"));
  REQUIRE_THROWS_WITH(ProjectionFromIntrinsics(k, 640, 480, 100, 10), Catch::Contains("far_mm > near_mm"));
  REQUIRE_THROWS_WITH(ProjectionFromIntrinsics(k, 640, 480, 0, 10), Catch::Contains("near_mm > 0"));
}

}  // namespace
}  // namespace ppc
