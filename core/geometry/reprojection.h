// Reprojection errors. Eq. (1) of the paper: the mean distance, in pixels of the estimate's
// zoom-in patch, between the model points projected under the estimate and under the truth:
//   e = 1/M sum_i || P_est(R_est p_i + t_est) - P_est(R_gt p_i + t_gt) ||.
// The critic learns e; the oracle critic evaluates it exactly.
#pragma once

#include <Eigen/Core>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"

namespace ppc {

// Mean 2D distance of `points_in_model` (3 x M, mm) projected with `k` under both poses.
// Points behind the camera (z <= 1e-6 mm) are clamped to z = 1e-6 mm so the result stays finite.
double MeanReprojectionErrorPx(const Intrinsics& k,
                               const Eigen::Matrix3Xd& points_in_model,
                               const Rigid3d& est,
                               const Rigid3d& gt);

// Eq. (1): the error in pixels of the estimate's N x N zoom-in patch.
// @param k              full-image intrinsics
// @param points_in_model model points (3 x M, mm)
// @param diameter_mm    object diameter
// @param zoom_scale     window side / projected diameter (1.2)
// @param patch_size     N; ppc measures errors in a 512 px reference patch whatever the network's
//                       input size, so error values mean the same in every profile
double PatchReprojectionErrorPx(const Intrinsics& k,
                                const Eigen::Matrix3Xd& points_in_model,
                                double diameter_mm,
                                double zoom_scale,
                                int patch_size,
                                const Rigid3d& est,
                                const Rigid3d& gt);

}  // namespace ppc
