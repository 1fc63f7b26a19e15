// Pose errors of the paper's metrics (section 4.2; ARCHITECTURE.md "Metric definitions"). Poses are
// cam_from_model (mm); model points are the model's vertices (3 x N, mm, model frame).
//   ADD    mean_p |(R_e p + t_e) - (R_g p + t_g)|
//   ADD-S  mean_p min_q |(R_g p + t_g) - (R_e q + t_e)|   (BOP toolkit `adi`; closest point)
//   reproj mean_p |pi_K(R_e p + t_e) - pi_K(R_g p + t_g)| (px, the scene's cam_K)
//   5cm/5deg  angle(R_e R_g^T) <= 5 deg and |t_e - t_g| <= 50 mm
// The -s variants take the minimum over the object's symmetry set S (identity included), the
// ground truth replaced by gt * S = (R_g R_s, R_g t_s + t_g).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "core/metrics/kd_tree.h"

namespace ppc {

// ADD (mm). Precondition: points non-empty.
double AddError(const Eigen::Matrix3Xd& points, const Rigid3d& est, const Rigid3d& gt);

// ADD-S (mm) with `tree` built over `points` (model frame; the same point set, any order). The
// closest estimate-posed point to gt * p is est * q for the model point q nearest to est^-1 gt p,
// so one tree serves every pose. Exact (equals a brute-force search up to summation order).
double AddSError(const PointKdTree& tree, const Eigen::Matrix3Xd& points, const Rigid3d& est, const Rigid3d& gt);

// Mean 2D reprojection distance (px) with intrinsics `k` (points behind the camera clamped as in
// MeanReprojectionErrorPx).
double ReprojError(const Intrinsics& k, const Eigen::Matrix3Xd& points, const Rigid3d& est, const Rigid3d& gt);

// min over `symmetries` (model_from_model, non-empty) of ReprojError(k, points, est, gt * S).
double ReprojSError(const Intrinsics& k,
                    const Eigen::Matrix3Xd& points,
                    const std::vector<Rigid3d>& symmetries,
                    const Rigid3d& est,
                    const Rigid3d& gt);

// Rotation error (deg, angle of R_e R_g^T in [0, 180]) and translation error (mm).
struct DegMmError {
  double rot_deg = 0.0;
  double trans_mm = 0.0;
};
DegMmError RotTransError(const Rigid3d& est, const Rigid3d& gt);

// The 5cm/5deg(-s) verdict and a scalar for matching estimates to instances:
// score = max(rot_deg / rot_limit, trans_mm / trans_limit) (<= 1 for a pass), minimised over the
// symmetry set; `pass` is true if one symmetry meets both limits (rot <= rot_limit, trans <= trans_limit).
struct DegMmVerdict {
  double score = 0.0;
  bool pass = false;
};
DegMmVerdict DegMmCheck(const std::vector<Rigid3d>& symmetries,
                        const Rigid3d& est,
                        const Rigid3d& gt,
                        double rot_limit_deg,
                        double trans_limit_mm);

// Everything the metrics need about one object, built once per scoring run.
struct MetricObject {
  int obj_id = 0;
  double diameter_mm = 0.0;
  bool symmetric = false;                   // ADD(-S) uses ADD-S when true
  Eigen::Matrix3Xd points;                  // model vertices, mm
  std::vector<Rigid3d> symmetries;          // identity first (ObjectInfo::SymmetryTransforms)
  std::vector<Rigid3d> bop_symmetries;      // BOP's sampling (BopSymmetryTransforms, max_sym_disc_step 0.01)
  std::shared_ptr<const PointKdTree> tree;  // over `points` (ADD-S, and the adi column of every object)
};

}  // namespace ppc
