#include "core/metrics/bop_errors.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/so3.h"
#include "core/geometry/symmetry.h"
#include "core/util/check.h"

namespace ppc {

std::vector<Rigid3d> BopSymmetryTransforms(const ObjectInfo& info, double max_sym_disc_step) {
  PPC_CHECK_GT(max_sym_disc_step, 0.0);
  std::vector<Rigid3d> discrete = {Rigid3d()};
  discrete.insert(discrete.end(), info.symmetries_discrete.begin(), info.symmetries_discrete.end());
  std::vector<Rigid3d> continuous;
  for (const ContinuousSymmetry& c : info.symmetries_continuous) {
    const int n = static_cast<int>(std::ceil(M_PI / max_sym_disc_step));
    const double step = 2.0 * M_PI / n;
    for (int i = 0; i < n; ++i) {
      continuous.push_back(RotationAboutAxis(c.axis, c.offset_mm, RadToDeg(i * step)));
    }
  }
  if (continuous.empty()) return discrete;
  std::vector<Rigid3d> out;
  out.reserve(discrete.size() * continuous.size());
  for (const Rigid3d& s : discrete) {
    for (const Rigid3d& c : continuous) out.push_back(c * s);
  }
  return out;
}

double MssdError(const Eigen::Matrix3Xd& points,
                 const std::vector<Rigid3d>& symmetries,
                 const Rigid3d& est,
                 const Rigid3d& gt) {
  PPC_CHECK_GT(points.cols(), 0);
  PPC_CHECK(!symmetries.empty());
  const Eigen::Matrix3Xd est_pts = (est.rotation * points).colwise() + est.translation;
  double best = std::numeric_limits<double>::infinity();
  for (const Rigid3d& s : symmetries) {
    const Rigid3d g = gt * s;
    const Eigen::Matrix3Xd gt_pts = (g.rotation * points).colwise() + g.translation;
    best = std::min(best, (est_pts - gt_pts).colwise().norm().maxCoeff());
  }
  return best;
}

namespace {

Eigen::Matrix2Xd Project(const Intrinsics& k, const Eigen::Matrix3Xd& points, const Rigid3d& pose) {
  const Eigen::Matrix3Xd in_cam = (pose.rotation * points).colwise() + pose.translation;
  Eigen::Matrix2Xd uv(2, in_cam.cols());
  uv.row(0) = (k.fx * in_cam.row(0).array() / in_cam.row(2).array() + k.cx).matrix();
  uv.row(1) = (k.fy * in_cam.row(1).array() / in_cam.row(2).array() + k.cy).matrix();
  return uv;
}

}  // namespace

double MspdError(const Intrinsics& k,
                 const Eigen::Matrix3Xd& points,
                 const std::vector<Rigid3d>& symmetries,
                 const Rigid3d& est,
                 const Rigid3d& gt) {
  PPC_CHECK_GT(points.cols(), 0);
  PPC_CHECK(!symmetries.empty());
  const Eigen::Matrix2Xd est_uv = Project(k, points, est);
  double best = std::numeric_limits<double>::infinity();
  for (const Rigid3d& s : symmetries) {
    best = std::min(best, (est_uv - Project(k, points, gt * s)).colwise().norm().maxCoeff());
  }
  return best;
}

cv::Mat DepthToDistance(const cv::Mat& depth_mm, const Intrinsics& k) {
  PPC_CHECK_EQ(depth_mm.type(), CV_32FC1);
  cv::Mat dist(depth_mm.size(), CV_64FC1);
  for (int v = 0; v < depth_mm.rows; ++v) {
    const float* z = depth_mm.ptr<float>(v);
    double* d = dist.ptr<double>(v);
    const double y = (v - k.cy) / k.fy;
    for (int u = 0; u < depth_mm.cols; ++u) {
      const double x = (u - k.cx) / k.fx;
      d[u] = static_cast<double>(z[u]) * std::sqrt(x * x + y * y + 1.0);
    }
  }
  return dist;
}

namespace {

// bop19: (d_model - d_test <= delta or d_test == 0) and d_model > 0.
cv::Mat VisibleWhere(const cv::Mat& dist_test, const cv::Mat& dist_model, double delta_mm) {
  PPC_CHECK_EQ(dist_test.type(), CV_64FC1);
  PPC_CHECK_EQ(dist_model.type(), CV_64FC1);
  PPC_CHECK(dist_test.size() == dist_model.size());
  cv::Mat mask(dist_test.size(), CV_8UC1);
  for (int v = 0; v < mask.rows; ++v) {
    const double* t = dist_test.ptr<double>(v);
    const double* m = dist_model.ptr<double>(v);
    uchar* out = mask.ptr<uchar>(v);
    for (int u = 0; u < mask.cols; ++u) out[u] = m[u] > 0 && (m[u] - t[u] <= delta_mm || t[u] == 0) ? 1 : 0;
  }
  return mask;
}

}  // namespace

cv::Mat EstimateVisibMaskGt(const cv::Mat& dist_test, const cv::Mat& dist_gt, double delta_mm) {
  return VisibleWhere(dist_test, dist_gt, delta_mm);
}

cv::Mat EstimateVisibMaskEst(const cv::Mat& dist_test,
                             const cv::Mat& dist_est,
                             const cv::Mat& visib_gt,
                             double delta_mm) {
  PPC_CHECK_EQ(visib_gt.type(), CV_8UC1);
  PPC_CHECK(visib_gt.size() == dist_est.size());
  cv::Mat mask = VisibleWhere(dist_test, dist_est, delta_mm);
  for (int v = 0; v < mask.rows; ++v) {
    const double* e = dist_est.ptr<double>(v);
    const uchar* g = visib_gt.ptr<uchar>(v);
    uchar* out = mask.ptr<uchar>(v);
    for (int u = 0; u < mask.cols; ++u) out[u] = out[u] || (g[u] && e[u] > 0) ? 1 : 0;
  }
  return mask;
}

VsdCounts ComputeVsdCounts(const cv::Mat& depth_test,
                           const cv::Mat& depth_est,
                           const cv::Mat& depth_gt,
                           const Intrinsics& k,
                           double delta_mm,
                           double diameter_mm) {
  PPC_CHECK_GT(diameter_mm, 0.0);
  PPC_CHECK(depth_test.size() == depth_est.size() && depth_test.size() == depth_gt.size());
  const cv::Mat dist_test = DepthToDistance(depth_test, k);
  const cv::Mat dist_est = DepthToDistance(depth_est, k);
  const cv::Mat dist_gt = DepthToDistance(depth_gt, k);
  const cv::Mat visib_gt = EstimateVisibMaskGt(dist_test, dist_gt, delta_mm);
  const cv::Mat visib_est = EstimateVisibMaskEst(dist_test, dist_est, visib_gt, delta_mm);
  VsdCounts c;
  for (int v = 0; v < visib_gt.rows; ++v) {
    const uchar* g = visib_gt.ptr<uchar>(v);
    const uchar* e = visib_est.ptr<uchar>(v);
    const double* dg = dist_gt.ptr<double>(v);
    const double* de = dist_est.ptr<double>(v);
    for (int u = 0; u < visib_gt.cols; ++u) {
      if (!g[u] && !e[u]) continue;
      ++c.union_count;
      if (g[u] && e[u]) {
        c.dists.push_back(std::abs(dg[u] - de[u]) / diameter_mm);
      } else {
        ++c.complement_count;
      }
    }
  }
  return c;
}

std::vector<double> VsdErrors(const VsdCounts& counts, const std::vector<double>& taus) {
  std::vector<double> errors;
  for (double tau : taus) {
    if (counts.union_count == 0) {
      errors.push_back(1.0);
      continue;
    }
    const auto costly = std::count_if(counts.dists.begin(), counts.dists.end(), [tau](double d) { return d >= tau; });
    errors.push_back(static_cast<double>(costly + counts.complement_count) / counts.union_count);
  }
  return errors;
}

}  // namespace ppc
