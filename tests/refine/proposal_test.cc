#include "core/refine/proposal.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <limits>

#include "core/geometry/so3.h"
#include "core/refine/refine_options.h"
#include "core/util/config.h"
#include "tests/refine/refine_fixtures.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using testing::kLmCam;

TEST_CASE("Proposal.NegativeDepthCorrectionClosedForm", "[refine]") {
  Rng rng = testing::SeededRng("Proposal.NegativeDepthCorrectionClosedForm");
  for (int trial = 0; trial < 50; ++trial) {
    const Rigid3d bad(RandomRotation(rng),
                      Eigen::Vector3d(Uniform(rng, -80, 80), Uniform(rng, -60, 60), -Uniform(rng, 500, 1500)));
    const Rigid3d fixed = CorrectNegativeDepth(bad);
    // t -> -t, R -> diag(-1, -1, 1) R.
    CHECK((fixed.translation + bad.translation).norm() < 1e-12);
    CHECK((fixed.rotation - Eigen::Vector3d(-1, -1, 1).asDiagonal() * bad.rotation).norm() < 1e-12);
    CHECK(fixed.translation.z() > 0);
    CHECK(std::abs(fixed.rotation.determinant() - 1.0) < 1e-12);
    // Same projection for model points on the plane through the centre parallel to the image.
    for (int i = 0; i < 10; ++i) {
      const Eigen::Vector3d in_plane_cam(Uniform(rng, -50, 50), Uniform(rng, -50, 50), 0.0);
      const Eigen::Vector3d p_model = bad.rotation.transpose() * in_plane_cam;
      const Eigen::Vector3d a = bad * p_model, b = fixed * p_model;
      CHECK((kLmCam.Project(a) - kLmCam.Project(b)).norm() < 1e-9);
    }
    // Involution.
    const Rigid3d twice = CorrectNegativeDepth(fixed);
    CHECK((twice.rotation - bad.rotation).norm() < 1e-12);
  }
}

TEST_CASE("Proposal.CheckStatus", "[refine]") {
  const Rigid3d ok(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 800));
  CHECK(CheckProposal(ok, kLmCam, 640, 480, 100, 1.2) == RefineStatus::kOk);
  Rigid3d nan = ok;
  nan.rotation(1, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK(CheckProposal(nan, kLmCam, 640, 480, 100, 1.2) == RefineStatus::kNonFinite);
  Rigid3d inf = ok;
  inf.translation.x() = std::numeric_limits<double>::infinity();
  CHECK(CheckProposal(inf, kLmCam, 640, 480, 100, 1.2) == RefineStatus::kNonFinite);
  const Rigid3d far_left(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-2000, 0, 800));
  CHECK(CheckProposal(far_left, kLmCam, 640, 480, 100, 1.2) == RefineStatus::kOutsideImage);
  const Rigid3d behind(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, -800));
  CHECK(CheckProposal(behind, kLmCam, 640, 480, 100, 1.2) == RefineStatus::kOutsideImage);
  // Centre just outside the image but the window overlaps it: refinable.
  const Rigid3d edge(Eigen::Matrix3d::Identity(), kLmCam.Backproject({-20, 240}, 800));
  CHECK(CheckProposal(edge, kLmCam, 640, 480, 100, 1.2) == RefineStatus::kOk);
  CHECK(std::string(RefineStatusName(RefineStatus::kOutsideImage)) == "outside_image");
}

TEST_CASE("Proposal.SymmetricTwin", "[refine]") {
  CHECK_FALSE(SymmetricTwin({}, {}, {}).has_value());
  const Rigid3d s(ExpSO3(Eigen::Vector3d(0, 0, M_PI)), Eigen::Vector3d(1, 2, 0));
  const auto discrete = SymmetricTwin({s}, {Eigen::Vector3d::UnitX()}, {Eigen::Vector3d::Zero()});
  REQUIRE(discrete.has_value());
  CHECK((discrete->translation - s.translation).norm() < 1e-12);
  const auto cont = SymmetricTwin({}, {Eigen::Vector3d(0, 0, 2)}, {Eigen::Vector3d(10, 0, 0)});
  REQUIRE(cont.has_value());
  CHECK(RotationAngleDeg(cont->rotation) == Approx(180.0));
  // Points on the axis stay put; the axis passes through the offset.
  CHECK((*cont * Eigen::Vector3d(10, 0, 5) - Eigen::Vector3d(10, 0, 5)).norm() < 1e-9);
  CHECK((*cont * Eigen::Vector3d(20, 0, 0) - Eigen::Vector3d(0, 0, 0)).norm() < 1e-9);
}

TEST_CASE("RefineOptions.ScheduleIsPiecewiseCosine", "[refine]") {
  const RefineOptions o;
  CHECK(o.rotation.schedule.At(0) == Approx(1.0));
  CHECK(o.rotation.schedule.At(25) == Approx(0.515));
  CHECK(o.rotation.schedule.At(50) == Approx(0.03));
  CHECK(o.rotation.schedule.At(99) == Approx(0.03));
  CHECK(o.depth.schedule.At(10) == Approx(0.5));
  CHECK(o.depth.schedule.At(75) == Approx(0.255));
  CHECK(o.depth.schedule.At(100) == Approx(0.01));
  CHECK(o.lateral.schedule.At(60) == Approx(1.0));
  // Choices are read by name; an unknown one names the key and the choices.
  RefineOptions read;
  ReadOptions(YAML::Load("{gradient: central, result: best}"), "test:", &read);
  CHECK(read.gradient == GradientScheme::kCentral);
  CHECK(read.result == ResultIterate::kBest);
  CHECK_THROWS_WITH(ReadOptions(YAML::Load("{gradient: backward}"), "test:", &read),
                    Catch::Contains("test: gradient: expected one of forward_random_sign, central, got 'backward'"));
}

}  // namespace
}  // namespace ppc
