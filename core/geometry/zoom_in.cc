#include "core/geometry/zoom_in.h"

#include <opencv2/imgproc.hpp>

#include "core/util/check.h"

namespace ppc {

// With pixel centres at integers the window's left edge is at center - side/2 - 0.5 + 0.5 in
// edge coordinates, so u' + 0.5 = (u + 0.5 - (c + 0.5 - s/2)) N/s, i.e.
// u' = (u - c + s/2) N/s - 0.5: the object centre lands on (N - 1)/2, the patch centre.
Eigen::Vector2d ZoomWindow::ToPatch(const Eigen::Vector2d& uv, int patch_size) const {
  const double a = Scale(patch_size);
  return ((uv - center_px).array() * a + patch_size / 2.0 - 0.5).matrix();
}

Eigen::Vector2d ZoomWindow::FromPatch(const Eigen::Vector2d& uv_patch, int patch_size) const {
  const double a = Scale(patch_size);
  return ((uv_patch.array() + 0.5 - patch_size / 2.0) / a).matrix() + center_px;
}

cv::Mat ZoomWindow::AffineToPatch(int patch_size) const {
  const double a = Scale(patch_size);
  const Eigen::Vector2d b = ToPatch(Eigen::Vector2d::Zero(), patch_size);
  return (cv::Mat_<double>(2, 3) << a, 0, b.x(), 0, a, b.y());
}

ZoomWindow ComputeZoomWindow(const Intrinsics& k, const Rigid3d& cam_from_model, double diameter_mm, double scale) {
  const Eigen::Vector3d& t = cam_from_model.translation;
  PPC_CHECK_MSG(t.allFinite(), "pose translation is not finite");
  PPC_CHECK_MSG(t.z() > 1e-6, "object centre is not in front of the camera (z = " << t.z() << " mm)");
  PPC_CHECK_GT(diameter_mm, 0.0);
  PPC_CHECK_GT(scale, 0.0);
  ZoomWindow w;
  w.center_px = k.Project(t);
  w.side_px = scale * diameter_mm * 0.5 * (k.fx + k.fy) / t.z();
  return w;
}

Intrinsics PatchIntrinsics(const Intrinsics& k, const ZoomWindow& window, int patch_size) {
  PPC_CHECK_GT(patch_size, 0);
  const double a = window.Scale(patch_size);
  const Eigen::Vector2d c = window.ToPatch({k.cx, k.cy}, patch_size);
  return {k.fx * a, k.fy * a, c.x(), c.y()};
}

cv::Mat WarpToPatch(const cv::Mat& image, const ZoomWindow& window, int patch_size, int interpolation) {
  PPC_CHECK(!image.empty());
  PPC_CHECK_GT(patch_size, 0);
  cv::Mat patch;
  cv::warpAffine(image, patch, window.AffineToPatch(patch_size), cv::Size(patch_size, patch_size), interpolation,
                 cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return patch;
}

}  // namespace ppc
