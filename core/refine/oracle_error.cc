#include "core/refine/oracle_error.h"

#include <algorithm>
#include <limits>

#include "core/geometry/reprojection.h"
#include "core/util/check.h"

namespace ppc {

OracleErrorFunction::OracleErrorFunction(const Intrinsics& k,
                                         const Eigen::Matrix3Xd& points_in_model,
                                         double diameter_mm,
                                         const Rigid3d& gt,
                                         const std::vector<Rigid3d>& symmetries,
                                         const OracleErrorOptions& options)
    : k_(k), diameter_mm_(diameter_mm), options_(options) {
  PPC_CHECK_GT(points_in_model.cols(), 0);
  PPC_CHECK_GT(diameter_mm, 0.0);
  PPC_CHECK_GT(options.max_points, 0);
  const Eigen::Index n = points_in_model.cols();
  const Eigen::Index m = std::min<Eigen::Index>(n, options.max_points);
  points_.resize(3, m);
  for (Eigen::Index i = 0; i < m; ++i) points_.col(i) = points_in_model.col(i * n / m);
  if (symmetries.empty()) {
    gts_.push_back(gt);
  } else {
    for (const Rigid3d& s : symmetries) gts_.push_back(gt * s);
  }
}

std::vector<double> OracleErrorFunction::Evaluate(const std::vector<Rigid3d>& cam_from_model) {
  ++calls_;
  poses_ += static_cast<long long>(cam_from_model.size());
  std::vector<double> errors;
  errors.reserve(cam_from_model.size());
  for (const Rigid3d& pose : cam_from_model) {
    double best = std::numeric_limits<double>::infinity();
    for (const Rigid3d& gt : gts_) {
      best = std::min(best, PatchReprojectionErrorPx(k_, points_, diameter_mm_, options_.zoom_scale,
                                                     options_.reference_size, pose, gt));
    }
    errors.push_back(best);
  }
  return errors;
}

}  // namespace ppc
