#include "core/geometry/so3.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

TEST_CASE("SO3.ExpLogNearZero", "[geometry]") {
  Rng rng = testing::SeededRng("SO3.ExpLogNearZero");
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d w =
        Eigen::Vector3d(Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1)) * std::pow(10.0, Uniform(rng, -9, -1));
    const Eigen::Matrix3d r = ExpSO3(w);
    CHECK((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    CHECK((LogSO3(r) - w).norm() < 1e-12 + 1e-9 * w.norm());
  }
}

TEST_CASE("SO3.ExpLogNearPi", "[geometry]") {
  Rng rng = testing::SeededRng("SO3.ExpLogNearPi");
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d axis = RandomUnitVector(rng);
    const double angle = M_PI - std::pow(10.0, Uniform(rng, -8, -1));
    const Eigen::Matrix3d r = ExpSO3(axis * angle);
    // Closed form: Rodrigues' rotation about `axis`.
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    CHECK((r - expected).norm() < 1e-12);
    CHECK((ExpSO3(LogSO3(r)) - r).norm() < 1e-9);
    CHECK(LogSO3(r).norm() == Approx(angle).margin(1e-7));
  }
}

TEST_CASE("SO3.HatVeeAndAngle", "[geometry]") {
  const Eigen::Vector3d w(0.1, -0.2, 0.3), v(1, 2, 3);
  CHECK((Hat(w) * v - w.cross(v)).norm() < 1e-15);
  CHECK((Vee(Hat(w)) - w).norm() == 0.0);
  CHECK(RotationAngleDeg(ExpSO3(Eigen::Vector3d(0, 0, DegToRad(37.0)))) == Approx(37.0));
  CHECK(RotationAngleDeg(Eigen::Matrix3d::Identity()) == 0.0);
}

TEST_CASE("SO3.RandomRotationIsUniformish", "[geometry]") {
  Rng rng = testing::SeededRng("SO3.RandomRotationIsUniformish");
  // For the Haar measure, the mean of trace(R) is 0 and E[R] = 0.
  Eigen::Matrix3d mean = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 20000; ++i) mean += RandomRotation(rng) / 20000.0;
  CHECK(mean.norm() < 0.05);
}

TEST_CASE("SO3.ProjectToRotation", "[geometry]") {
  const Eigen::Matrix3d r = ExpSO3(Eigen::Vector3d(0.3, 0.2, -1.0));
  Eigen::Matrix3d noisy = r;
  noisy(0, 1) += 1e-4;
  const Eigen::Matrix3d p = ProjectToRotation(noisy);
  CHECK(p.determinant() == Approx(1.0));
  CHECK((p - r).norm() < 1e-4);
}

}  // namespace
}  // namespace ppc
