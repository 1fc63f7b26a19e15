#include "core/geometry/rigid3.h"

namespace ppc {

Eigen::Matrix3Xd Transform(const Rigid3d& b_from_a, const Eigen::Matrix3Xd& points_in_a) {
  return (b_from_a.rotation * points_in_a).colwise() + b_from_a.translation;
}

}  // namespace ppc
