// The BOP 19 pose errors (Hodan et al., "BOP Challenge 2020 on 6D Object Localization", ECCVW 2020;
// bop_toolkit pose_error.py / visibility.py). Poses are cam_from_model (mm), points are model
// vertices (3 x N, mm), symmetries model_from_model (BopSymmetryTransforms), K the scene's cam_K.
//   MSSD = min_S max_p |est p - (gt S) p|                       (mm)
//   MSPD = min_S max_p |pi_K(est p) - pi_K((gt S) p)|           (px, plain pinhole projection)
//   VSD_tau = (#{p in V_gt & V_est : |D_gt(p) - D_est(p)| / d >= tau} + #(V_gt ^ V_est)) / #(V_gt | V_est)
//             (1 when the union is empty), D the distance from the camera centre (not z) of the
//             depth render, V the visibility masks of EstimateVisibMaskGt/Est, d the diameter.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "core/io/bop/models_info.h"

namespace ppc {

// The symmetry set as bop_toolkit's misc.get_symmetry_transformations builds it: the discrete set
// D = {I} U symmetries_discrete; each continuous symmetry sampled at n = ceil(pi / max_sym_disc_step)
// angles 2 pi i / n, i = 0 .. n-1 (0.01: n = 315, ~1.14 deg); the samples of all continuous symmetries
// are pooled (not composed with each other) into C; result {c * s : s in D, c in C} (s outer), or D
// when there is no continuous symmetry. Precondition: max_sym_disc_step > 0.
std::vector<Rigid3d> BopSymmetryTransforms(const ObjectInfo& info, double max_sym_disc_step = 0.01);

// MSSD (mm). Preconditions: points and symmetries non-empty.
double MssdError(const Eigen::Matrix3Xd& points,
                 const std::vector<Rigid3d>& symmetries,
                 const Rigid3d& est,
                 const Rigid3d& gt);

// MSPD (px) with intrinsics `k`. Preconditions: points and symmetries non-empty.
// @param k           the scene's cam_K
// @param points      model vertices (mm)
// @param symmetries  BopSymmetryTransforms of the object
// @param est, gt     cam_from_model (mm)
double MspdError(const Intrinsics& k,
                 const Eigen::Matrix3Xd& points,
                 const std::vector<Rigid3d>& symmetries,
                 const Rigid3d& est,
                 const Rigid3d& gt);

// Distance image (CV_64FC1, mm): |Backproject((u, v), z)| for depth z (CV_32FC1, mm) at integer
// pixel centres; 0 where the depth is 0.
cv::Mat DepthToDistance(const cv::Mat& depth_mm, const Intrinsics& k);

// bop_toolkit's "bop19" visibility: a pixel of the model render is visible where the model has a
// distance and it lies at most delta_mm behind the test distance, or the test has no depth there.
// Inputs CV_64FC1 distance images of one size; output CV_8UC1 (0/1).
cv::Mat EstimateVisibMaskGt(const cv::Mat& dist_test, const cv::Mat& dist_gt, double delta_mm);
// The same test for the estimate's render, united with V_gt where the estimate has a distance.
cv::Mat EstimateVisibMaskEst(const cv::Mat& dist_test,
                             const cv::Mat& dist_est,
                             const cv::Mat& visib_gt,
                             double delta_mm);

// VSD pixel counts of one (estimate, ground truth) pair, from which VsdErrors follow.
struct VsdCounts {
  int union_count = 0;        // #(V_gt | V_est)
  int complement_count = 0;   // #(V_gt | V_est) - #(V_gt & V_est)
  std::vector<double> dists;  // |D_gt - D_est| / diameter over V_gt & V_est
};
// @param depth_test  the test image's depth (CV_32FC1, mm, 0 = none)
// @param depth_est   depth render of the model under the estimate (CV_32FC1, mm, 0 = empty)
// @param depth_gt    depth render under the ground truth (same size)
// @param k           the scene's cam_K
// @param delta_mm    visibility tolerance (BOP: 15 mm)
// @param diameter_mm the object's diameter (vsd_normalized_by_diameter)
VsdCounts ComputeVsdCounts(const cv::Mat& depth_test,
                           const cv::Mat& depth_est,
                           const cv::Mat& depth_gt,
                           const Intrinsics& k,
                           double delta_mm,
                           double diameter_mm);
// VSD_tau for each tau (step cost: a pixel costs 1 when its normalised distance >= tau).
std::vector<double> VsdErrors(const VsdCounts& counts, const std::vector<double>& taus);

}  // namespace ppc
