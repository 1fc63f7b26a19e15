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
  PPC_CHECK_EQ(points.cols(), tree.size());
  const Rigid3d est_from_gt = est.Inverse() * gt;  // maps gt-posed model points into est's model frame
  // The tree's own order is spatially coherent: the previous query's nearest point and the query's
  // own model point give tight upper bounds (squared distances computed as the tree does).
  const Eigen::Matrix3Xd& pts = tree.points();
  auto dist_sq = [&pts](const Eigen::Vector3d& q, int j) {
    const double dx = q.x() - pts(0, j), dy = q.y() - pts(1, j), dz = q.z() - pts(2, j);
    return dx * dx + dy * dy + dz * dz;
  };
  int last = 0;
  double sum = 0.0;
  for (Eigen::Index i = 0; i < pts.cols(); ++i) {
    const Eigen::Vector3d q = est_from_gt.rotation * pts.col(i) + est_from_gt.translation;
    int nearest = static_cast<int>(i);
    double bound = dist_sq(q, nearest);
    const double via_last = dist_sq(q, last);
    if (via_last < bound) {
      bound = via_last;
      nearest = last;
    }
    sum += std::sqrt(tree.NearestSquaredDistance(q, bound, &nearest));
    last = nearest;
  }
  return sum / static_cast<double>(pts.cols());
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
