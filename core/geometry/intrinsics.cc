#include "core/geometry/intrinsics.h"

#include <cmath>

#include "core/util/check.h"

namespace ppc {

Eigen::Matrix3d Intrinsics::Matrix() const {
  Eigen::Matrix3d k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

Intrinsics Intrinsics::FromMatrix(const Eigen::Matrix3d& k) {
  PPC_CHECK_MSG(k.allFinite(), "K has non-finite entries");
  PPC_CHECK_GT(k(0, 0), 0.0);
  PPC_CHECK_GT(k(1, 1), 0.0);
  PPC_CHECK_MSG(std::abs(k(0, 1)) < 1e-9 && std::abs(k(1, 0)) < 1e-9 && std::abs(k(2, 0)) < 1e-9 &&
                    std::abs(k(2, 1)) < 1e-9 && std::abs(k(2, 2) - 1.0) < 1e-9,
                "K must be [fx 0 cx; 0 fy cy; 0 0 1]");
  return {k(0, 0), k(1, 1), k(0, 2), k(1, 2)};
}

Eigen::Matrix2Xd ProjectPoints(const Intrinsics& k, const Eigen::Matrix3Xd& points_in_cam) {
  Eigen::Matrix2Xd uv(2, points_in_cam.cols());
  for (Eigen::Index i = 0; i < points_in_cam.cols(); ++i) uv.col(i) = k.Project(points_in_cam.col(i));
  return uv;
}

}  // namespace ppc
