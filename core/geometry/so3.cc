#include "core/geometry/so3.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace ppc {

Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d a;
  a << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return a;
}

Eigen::Vector3d Vee(const Eigen::Matrix3d& a) { return {a(2, 1), a(0, 2), a(1, 0)}; }

Eigen::Matrix3d ExpSO3(const Eigen::Vector3d& w) {
  const double theta2 = w.squaredNorm();
  const Eigen::Matrix3d a = Hat(w);
  double s, c;  // sin(theta)/theta and (1-cos(theta))/theta^2
  if (theta2 < 1e-10) {
    s = 1.0 - theta2 / 6.0;
    c = 0.5 - theta2 / 24.0;
  } else {
    const double theta = std::sqrt(theta2);
    s = std::sin(theta) / theta;
    c = (1.0 - std::cos(theta)) / theta2;
  }
  return Eigen::Matrix3d::Identity() + s * a + c * a * a;
}

Eigen::Vector3d LogSO3(const Eigen::Matrix3d& rotation) {
  // Through the quaternion: atan2 keeps full precision near 0 and near pi, where the
  // acos-of-trace formula loses it.
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;  // angle in [0, pi]
  const Eigen::Vector3d v = q.vec();
  const double sin_half = v.norm();
  if (sin_half < 1e-12) return 2.0 * v;  // first order: w = 2 v
  const double angle = 2.0 * std::atan2(sin_half, q.w());
  return v * (angle / sin_half);
}

double RotationAngleDeg(const Eigen::Matrix3d& rotation) {
  const double c = std::clamp((rotation.trace() - 1.0) / 2.0, -1.0, 1.0);
  return RadToDeg(std::acos(c));
}

Eigen::Matrix3d RandomRotation(Rng& rng) {
  Eigen::Quaterniond q(Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1));
  q.normalize();
  return q.toRotationMatrix();
}

Eigen::Vector3d RandomUnitVector(Rng& rng) {
  // The draws keep the order of the expressions this function replaced (proposal_sampler.cc,
  // perturb_command.cc), so every seeded stream gives the bytes it gave before.
  Eigen::Vector3d v(Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1));
  while (v.norm() < 1e-9) v = Eigen::Vector3d(Normal(rng, 0, 1), Normal(rng, 0, 1), Normal(rng, 0, 1));
  return v.normalized();
}

Eigen::Matrix3d ProjectToRotation(const Eigen::Matrix3d& m) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

}  // namespace ppc
