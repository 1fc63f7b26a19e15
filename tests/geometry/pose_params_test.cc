#include "core/geometry/pose_params.h"

#include <catch2/catch.hpp>

#include "core/geometry/so3.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

const Intrinsics kCam{572.4, 573.6, 325.3, 242.0};

TEST_CASE("PoseParams.RoundTrip", "[geometry]") {
  Rng rng = testing::SeededRng("PoseParams.RoundTrip");
  for (int i = 0; i < 100; ++i) {
    const Rigid3d initial(RandomRotation(rng),
                          Eigen::Vector3d(Uniform(rng, -100, 100), Uniform(rng, -80, 80), Uniform(rng, 400, 1500)));
    const PoseParameterization param(kCam, initial, 150.0, 1.2, 512);
    PoseParams p;
    p.rotation = Eigen::Vector3d(Normal(rng, 0, 0.3), Normal(rng, 0, 0.3), Normal(rng, 0, 0.3));
    p.lateral_px = Eigen::Vector2d(Normal(rng, 0, 30), Normal(rng, 0, 30));
    p.log_depth = Normal(rng, 0, 0.1);
    const Rigid3d pose = param.ToPose(p);
    const PoseParams back = param.FromPose(pose);
    CHECK((back.ToVector() - p.ToVector()).norm() < 1e-9);
    const Rigid3d again = param.ToPose(param.FromPose(pose));
    CHECK((again.rotation - pose.rotation).norm() < 1e-12);
    CHECK((again.translation - pose.translation).norm() < 1e-9);
  }
}

TEST_CASE("PoseParams.ZeroIsInitialAndMeaningIsAsDocumented", "[geometry]") {
  const Rigid3d initial(ExpSO3(Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(30, 10, 900));
  const PoseParameterization param(kCam, initial, 100.0, 1.2, 512);
  const Rigid3d zero = param.ToPose(PoseParams{});
  CHECK((zero.translation - initial.translation).norm() < 1e-9);
  CHECK((zero.rotation - initial.rotation).norm() < 1e-12);

  PoseParams p;
  p.log_depth = std::log(1.1);
  CHECK(param.ToPose(p).translation.z() == Approx(990.0));
  // Depth change keeps the projection of the centre (lateral decoupled from depth).
  const Eigen::Vector2d c0 = kCam.Project(initial.translation);
  CHECK((kCam.Project(param.ToPose(p).translation) - c0).norm() < 1e-9);

  p = PoseParams{};
  p.lateral_px = {10, 0};
  const ZoomWindow w = ComputeZoomWindow(kCam, initial, 100.0, 1.2);
  const Eigen::Vector2d moved = kCam.Project(param.ToPose(p).translation);
  CHECK((moved - c0).x() == Approx(10.0 / w.Scale(512)));
  CHECK((moved - c0).y() == Approx(0.0).margin(1e-9));
}

}  // namespace
}  // namespace ppc
