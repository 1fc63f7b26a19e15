#include "core/geometry/reprojection.h"

#include <algorithm>

#include "core/geometry/zoom_in.h"
#include "core/util/check.h"

namespace ppc {

double MeanReprojectionErrorPx(const Intrinsics& k,
                               const Eigen::Matrix3Xd& points_in_model,
                               const Rigid3d& est,
                               const Rigid3d& gt) {
  PPC_CHECK_GT(points_in_model.cols(), 0);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < points_in_model.cols(); ++i) {
    Eigen::Vector3d pe = est * Eigen::Vector3d(points_in_model.col(i));
    Eigen::Vector3d pg = gt * Eigen::Vector3d(points_in_model.col(i));
    pe.z() = std::max(pe.z(), 1e-6);
    pg.z() = std::max(pg.z(), 1e-6);
    sum += (k.Project(pe) - k.Project(pg)).norm();
  }
  return sum / static_cast<double>(points_in_model.cols());
}

double PatchReprojectionErrorPx(const Intrinsics& k,
                                const Eigen::Matrix3Xd& points_in_model,
                                double diameter_mm,
                                double zoom_scale,
                                int patch_size,
                                const Rigid3d& est,
                                const Rigid3d& gt) {
  const ZoomWindow window = ComputeZoomWindow(k, est, diameter_mm, zoom_scale);
  return MeanReprojectionErrorPx(PatchIntrinsics(k, window, patch_size), points_in_model, est, gt);
}

}  // namespace ppc
