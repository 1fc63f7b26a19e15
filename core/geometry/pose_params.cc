#include "core/geometry/pose_params.h"

#include <cmath>

#include "core/geometry/so3.h"

namespace ppc {

Eigen::Matrix<double, 6, 1> PoseParams::ToVector() const {
  Eigen::Matrix<double, 6, 1> v;
  v << rotation, lateral_px, log_depth;
  return v;
}

PoseParams PoseParams::FromVector(const Eigen::Matrix<double, 6, 1>& v) {
  PoseParams p;
  p.rotation = v.head<3>();
  p.lateral_px = v.segment<2>(3);
  p.log_depth = v(5);
  return p;
}

PoseParameterization::PoseParameterization(
    const Intrinsics& k, const Rigid3d& initial, double diameter_mm, double zoom_scale, int patch_size)
    : initial_(initial) {
  const ZoomWindow window = ComputeZoomWindow(k, initial, diameter_mm, zoom_scale);
  patch_k_ = PatchIntrinsics(k, window, patch_size);
  initial_center_patch_ = patch_k_.Project(initial.translation);
}

Rigid3d PoseParameterization::ToPose(const PoseParams& params) const {
  Rigid3d pose;
  pose.rotation = ExpSO3(params.rotation) * initial_.rotation;
  const double z = std::exp(params.log_depth) * initial_.translation.z();
  pose.translation = patch_k_.Backproject(initial_center_patch_ + params.lateral_px, z);
  return pose;
}

PoseParams PoseParameterization::FromPose(const Rigid3d& cam_from_model) const {
  PoseParams p;
  p.rotation = LogSO3(cam_from_model.rotation * initial_.rotation.transpose());
  p.lateral_px = patch_k_.Project(cam_from_model.translation) - initial_center_patch_;
  p.log_depth = std::log(cam_from_model.translation.z() / initial_.translation.z());
  return p;
}

}  // namespace ppc
