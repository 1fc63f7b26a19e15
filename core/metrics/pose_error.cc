#include "core/metrics/pose_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/reprojection.h"
#include "core/geometry/so3.h"
#include "core/util/check.h"

namespace ppc {

double AddError(const Eigen::Matrix3Xd& points, const Rigid3d& est, const Rigid3d& gt) {
  PPC_CHECK_GT(points.cols(), 0);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d p = points.col(i);
    sum += ((est.rotation * p + est.translation) - (gt.rotation * p + gt.translation)).norm();
  }
  return sum / static_cast<double>(points.cols());
}

double AddSError(const PointKdTree& tree, const Eigen::Matrix3Xd& points, const Rigid3d& est, const Rigid3d& gt) {
  PPC_CHECK_GT(points.cols(), 0);
  const Rigid3d est_from_gt = est.Inverse() * gt;  // maps gt-posed model points into est's model frame
  double sum = 0.0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d p = points.col(i);
    const Eigen::Vector3d q = est_from_gt.rotation * p + est_from_gt.translation;
    // The distance to p itself bounds the nearest distance from above (computed as the tree does).
    const double dx = q.x() - p.x(), dy = q.y() - p.y(), dz = q.z() - p.z();
    sum += std::sqrt(tree.NearestSquaredDistance(q, dx * dx + dy * dy + dz * dz));
  }
  return sum / static_cast<double>(points.cols());
}

double ReprojError(const Intrinsics& k, const Eigen::Matrix3Xd& points, const Rigid3d& est, const Rigid3d& gt) {
  return MeanReprojectionErrorPx(k, points, est, gt);
}

double ReprojSError(const Intrinsics& k,
                    const Eigen::Matrix3Xd& points,
                    const std::vector<Rigid3d>& symmetries,
                    const Rigid3d& est,
                    const Rigid3d& gt) {
  PPC_CHECK(!symmetries.empty());
  double best = std::numeric_limits<double>::infinity();
  for (const Rigid3d& s : symmetries) best = std::min(best, ReprojError(k, points, est, gt * s));
  return best;
}

DegMmError RotTransError(const Rigid3d& est, const Rigid3d& gt) {
  return {RotationAngleDeg(est.rotation * gt.rotation.transpose()), (est.translation - gt.translation).norm()};
}

DegMmVerdict DegMmCheck(const std::vector<Rigid3d>& symmetries,
                        const Rigid3d& est,
                        const Rigid3d& gt,
                        double rot_limit_deg,
                        double trans_limit_mm) {
  PPC_CHECK(!symmetries.empty());
  PPC_CHECK_GT(rot_limit_deg, 0.0);
  PPC_CHECK_GT(trans_limit_mm, 0.0);
  DegMmVerdict v;
  v.score = std::numeric_limits<double>::infinity();
  for (const Rigid3d& s : symmetries) {
    const DegMmError e = RotTransError(est, gt * s);
    v.score = std::min(v.score, std::max(e.rot_deg / rot_limit_deg, e.trans_mm / trans_limit_mm));
    v.pass = v.pass || (e.rot_deg <= rot_limit_deg && e.trans_mm <= trans_limit_mm);
  }
  return v;
}

}  // namespace ppc
