// BOP 19 matching and average recall (bop_toolkit pose_matching.py, score.py, eval_bop19_pose.py).
// Per (frame, object): only ground-truth instances with visib_fract >= visib_gt_min (0.1) are valid
// (targets); the inst_count highest-scored estimates (inst_count from the targets file, else the
// number of valid instances; ties: file order) are taken in score order, and for each threshold
// separately each is matched to the still-unmatched valid instance with the lowest error below the
// threshold (strictly; ties: the lowest GT index). Recall_th = matched valid instances / valid
// instances; AR_X = mean over X's thresholds (for VSD over every (tau, threshold) pair); AR = mean of
// AR_VSD, AR_MSSD, AR_MSPD. Errors are normalised as BOP does before the threshold: MSSD and the VSD
// distances by the diameter, MSPD by 640 / image width.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "core/metrics/bop_errors.h"
#include "core/metrics/pose_error.h"

namespace ppc {

// {start + i step : i = 0 .. count-1}, the values numpy.arange gives (bop_toolkit's thresholds are
// np.arange(0.05, 0.51, 0.05): 0.15000000000000002, not 0.15, which decides errors equal to 0.15).
std::vector<double> ArangeLike(double start, double step, int count);

struct BopOptions {
  std::vector<double> mssd_th = ArangeLike(0.05, 0.05, 10);  // x diameter: 0.05 .. 0.5
  std::vector<double> mspd_th = ArangeLike(5, 5, 10);        // px at 640 px image width: 5 .. 50
  std::vector<double> vsd_tau = ArangeLike(0.05, 0.05, 10);  // x diameter: 0.05 .. 0.5
  std::vector<double> vsd_th = ArangeLike(0.05, 0.05, 10);   // VSD error: 0.05 .. 0.5
  double vsd_delta_mm = 15.0;                                // visibility tolerance (mm)
  double visib_gt_min = 0.1;                                 // valid instances: visib_fract >= this
  int image_width = 0;  // px, for the MSPD normalisation (BOP: the dataset's width); > 0
  void Check() const;   // non-empty positive threshold lists, delta > 0, width > 0
};

// The test depth and depth renders VSD needs (implemented in eval/ with the EGL renderer).
class DepthSource {
 public:
  virtual ~DepthSource() = default;
  // The frame's depth, CV_32FC1 mm (0 = none). IoError naming the file when unreadable.
  virtual cv::Mat TestDepth(int scene_id, int im_id) = 0;
  // Depth render (CV_32FC1, camera z in mm, 0 = empty) of the object's model under `cam_from_model`.
  virtual cv::Mat RenderDepth(int obj_id, const Rigid3d& cam_from_model, const Intrinsics& k, cv::Size size) = 0;
};

// One (frame, object) group to score with the BOP metrics.
struct BopGroupInput {
  const MetricObject* object = nullptr;
  int scene_id = 0, im_id = 0;
  Intrinsics k;
  std::vector<Rigid3d> gts;   // the object's instances in the frame
  std::vector<bool> valid;    // per instance: visib_fract >= visib_gt_min (and a target)
  int inst_count = 0;         // estimates considered
  std::vector<Rigid3d> ests;  // estimates, highest score first (at least the first inst_count)
};

// Errors of one (estimate, instance) pair in BOP's units; NaN / empty where not computed.
struct BopPairErrors {
  double mssd_mm = 0.0;
  double mspd_px = 0.0;
  std::vector<double> vsd;  // per tau; empty for an invalid instance or without depth
};

struct BopGroupResult {
  std::vector<std::vector<BopPairErrors>> errors;         // [estimate][instance], every estimate of `ests`
  int targets = 0;                                        // valid instances
  std::vector<int> mssd_tp, mspd_tp, vsd_tp;              // per threshold; vsd_tp[tau * |vsd_th| + th]
  std::vector<int> mssd_passed, mspd_passed, vsd_passed;  // per instance: thresholds it was matched at
};

// Scores one group. `depth` null: VSD not computed (vsd_tp stays empty).
BopGroupResult ScoreBopGroup(const BopGroupInput& in, const BopOptions& options, DepthSource* depth);

// BOP's greedy matching of one threshold. errors[e][g]: normalised error of estimate e (score order)
// against instance g; returns per instance the matched estimate or -1.
std::vector<int> MatchBop(const std::vector<std::vector<double>>& errors,
                          const std::vector<bool>& valid,
                          double threshold);

// Matched-instance counts of one object, summed over its groups.
struct BopCounts {
  int targets = 0;
  std::vector<int> mssd_tp, mspd_tp, vsd_tp;
  void Add(const BopGroupResult& group);
  void Merge(const BopCounts& other);  // sums another object's counts (pooled AR)
  // Average recalls in percent; nullopt when targets == 0 (or, for VSD, when it was not computed).
  std::optional<double> ArMssd() const;
  std::optional<double> ArMspd() const;
  std::optional<double> ArVsd() const;
  std::optional<double> Ar() const;  // mean of the three; nullopt if one is
};

}  // namespace ppc
