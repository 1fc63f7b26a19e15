// The refinement parameterisation of the paper (sec. 3, Part III) around an initial pose theta_0:
//   rotation  R(theta_r) = exp([theta_r]_x) R_0            (left perturbation, radians)
//   lateral   theta_l = P_0(t) - P_0(t_0)                  (pixels of the initial N x N patch)
//   depth     z(theta_d) = exp(theta_d) z_0                (log depth ratio)
// P_0 is the projection into the initial zoom-in patch, fixed for the whole refinement, so the
// lateral and depth parameters are decoupled: t = z K_0^-1 [P_0(t_0) + theta_l; 1].
#pragma once

#include <Eigen/Core>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "core/geometry/zoom_in.h"

namespace ppc {

struct PoseParams {
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();    // theta_r, radians
  Eigen::Vector2d lateral_px = Eigen::Vector2d::Zero();  // theta_l, initial-patch pixels
  double log_depth = 0.0;                                // theta_d

  // Packed as [theta_r (3), theta_l (2), theta_d (1)].
  Eigen::Matrix<double, 6, 1> ToVector() const;
  static PoseParams FromVector(const Eigen::Matrix<double, 6, 1>& v);
};

class PoseParameterization {
 public:
  // @param k               full-image intrinsics
  // @param initial         theta_0 (cam_from_model, mm), centre in front of the camera
  // @param diameter_mm     object diameter
  // @param zoom_scale      window side / projected diameter (1.2)
  // @param patch_size      N of the patch the lateral pixels are measured in
  PoseParameterization(
      const Intrinsics& k, const Rigid3d& initial, double diameter_mm, double zoom_scale, int patch_size);

  Rigid3d ToPose(const PoseParams& params) const;
  // The inverse of ToPose (the rotation log is taken of R R_0^T, so |theta_r| <= pi).
  PoseParams FromPose(const Rigid3d& cam_from_model) const;

  const Rigid3d& initial() const { return initial_; }
  const Intrinsics& initial_patch_intrinsics() const { return patch_k_; }

 private:
  Rigid3d initial_;
  Intrinsics patch_k_;
  Eigen::Vector2d initial_center_patch_;
};

}  // namespace ppc
