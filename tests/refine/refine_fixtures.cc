#include "tests/refine/refine_fixtures.h"

#include "core/geometry/reprojection.h"
#include "core/geometry/so3.h"

namespace ppc::testing {

Eigen::Matrix3Xd MakeObjectPoints(Rng& rng, int n) {
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) {
    if (i % 5 == 0) {  // the handle breaks every symmetry of the box
      p.col(i) = Eigen::Vector3d(60 + Uniform(rng, 0, 40), 35 + Uniform(rng, -5, 5), 20 + Uniform(rng, -5, 5));
    } else {
      p.col(i) = Eigen::Vector3d(Uniform(rng, -60, 60), Uniform(rng, -35, 35), Uniform(rng, -20, 20));
    }
  }
  return p;
}

double Diameter(const Eigen::Matrix3Xd& points) {
  double d = 0.0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    d = std::max(d, (points.colwise() - points.col(i)).colwise().norm().maxCoeff());
  }
  return d;
}

Rigid3d RandomGtPose(Rng& rng) {
  const double z = Uniform(rng, 600, 1200);
  const Eigen::Vector2d uv(Uniform(rng, 120, 520), Uniform(rng, 100, 380));
  return {RandomRotation(rng), kLmCam.Backproject(uv, z)};
}

Rigid3d PerturbPose(
    Rng& rng, const Rigid3d& gt, double diameter, double rot_deg, double lateral_frac, double depth_frac) {
  const Eigen::Vector3d axis = RandomUnitVector(rng);
  const double phi = Uniform(rng, 0, 2 * M_PI);
  Rigid3d p = gt;
  p.rotation = ExpSO3(axis * DegToRad(rot_deg)) * gt.rotation;
  p.translation += lateral_frac * diameter * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
  p.translation.z() *= Bernoulli(rng, 0.5) ? 1.0 + depth_frac : 1.0 - depth_frac;
  return p;
}

bool Passes5cm5deg(const Rigid3d& est, const Rigid3d& gt) {
  return RotationAngleDeg(est.rotation * gt.rotation.transpose()) <= 5.0 &&
         (est.translation - gt.translation).norm() <= 50.0;
}

bool PassesReproj5px(const Eigen::Matrix3Xd& points, const Rigid3d& est, const Rigid3d& gt) {
  return MeanReprojectionErrorPx(kLmCam, points, est, gt) < 5.0;
}

}  // namespace ppc::testing
