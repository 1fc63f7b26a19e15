#include "core/geometry/symmetry.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/util/check.h"

namespace ppc {

bool IsRotation(const Eigen::Matrix3d& m, double* ortho_error) {
  const double ortho = (m * m.transpose() - Eigen::Matrix3d::Identity()).norm();
  if (ortho_error) *ortho_error = ortho;
  return ortho <= kRotationTolerance && m.determinant() > 0;
}

Rigid3d RotationAboutAxis(const Eigen::Vector3d& axis, const Eigen::Vector3d& offset_mm, double angle_deg) {
  PPC_CHECK_GT(axis.norm(), 0.0);
  const double angle = angle_deg * M_PI / 180.0;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return {r, offset_mm - r * offset_mm};
}

}  // namespace ppc
