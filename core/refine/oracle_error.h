// The oracle critic: the true eq. (1) error of each candidate against the ground truth
// (PatchReprojectionErrorPx, 512 px reference patch). No network and no renderings: the upper
// bound of the method and the test of the optimiser apart from learning (`--critics oracle`).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/refine/error_function.h"

namespace ppc {

struct OracleErrorOptions {
  double zoom_scale = 1.2;   // window side / projected diameter
  int reference_size = 512;  // reference patch N
  int max_points = 1000;     // model points used (evenly strided subset of the given points)
};

class OracleErrorFunction : public ErrorFunction {
 public:
  // @param k               full-image intrinsics
  // @param points_in_model model points (3 x M, mm), e.g. the mesh vertices
  // @param diameter_mm     object diameter
  // @param gt              ground-truth cam_from_model (mm)
  // @param symmetries      model_from_model symmetry transforms; if given, the error is the minimum
  //                        over gt * S (identity included by the caller), else against gt only
  OracleErrorFunction(const Intrinsics& k,
                      const Eigen::Matrix3Xd& points_in_model,
                      double diameter_mm,
                      const Rigid3d& gt,
                      const std::vector<Rigid3d>& symmetries = {},
                      const OracleErrorOptions& options = {});

  std::vector<double> Evaluate(const std::vector<Rigid3d>& cam_from_model) override;

  // Number of Evaluate calls and of poses evaluated so far.
  int calls() const { return calls_; }
  long long poses_evaluated() const { return poses_; }

 private:
  Intrinsics k_;
  Eigen::Matrix3Xd points_;
  double diameter_mm_;
  std::vector<Rigid3d> gts_;
  OracleErrorOptions options_;
  int calls_ = 0;
  long long poses_ = 0;
};

}  // namespace ppc
