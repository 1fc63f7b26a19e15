// Recall aggregation of the paper's tables (section 4.2; ARCHITECTURE.md "Metric definitions").
// Scored instances: every ground-truth instance of a scored object in the target frames (the
// (frame, object) pairs of a targets file when given, else every frame of the split). An
// instance without an estimate fails. Matching, per (frame, object) with n instances and m
// estimates, and separately for each metric: the k = min(n, m) highest-scored estimates (ties: the
// earlier line of the results file first) are taken in score order, each is assigned to the
// still-unassigned instance with the lowest error of that metric (ties: the lowest GT index), and
// the instance passes if that error meets the threshold. Recall = 100 passed / instances; the
// mean is over objects (in ascending obj_id). The BOP 19 average recalls (bop_recall.h) are scored
// beside them with BOP's own instance filter and matching, and every instance gets an
// InstanceRecord for the per-instance CSV (instances_csv.h).
#pragma once

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "core/io/bop/dataset.h"
#include "core/io/bop/results_csv.h"
#include "core/io/bop/targets.h"
#include "core/metrics/bop_recall.h"
#include "core/metrics/pose_error.h"

namespace ppc {

// The six metrics, in the order of the JSON and the tables.
enum class Metric { kAddS, kAdd, kReproj, kReprojS, kCm5Deg5, kCm5Deg5S };
constexpr int kNumMetrics = 6;
constexpr std::array<Metric, kNumMetrics> kAllMetrics = {Metric::kAddS,    Metric::kAdd,     Metric::kReproj,
                                                         Metric::kReprojS, Metric::kCm5Deg5, Metric::kCm5Deg5S};
// JSON key: add_s_0.1d (ADD-S for symmetric objects, ADD otherwise), add_0.1d, reproj_5px,
// reproj_s_5px, cm5_deg5, cm5_deg5_s.
const char* MetricKey(Metric metric);
// Table caption, e.g. "ADD(-S)-0.1d".
const char* MetricTitle(Metric metric);

// The BOP 19 average recalls (bop_recall.h), in the order of the JSON and the tables.
enum class BopMetric { kVsd, kMssd, kMspd, kAr };
constexpr std::array<BopMetric, 4> kAllBopMetrics = {BopMetric::kVsd, BopMetric::kMssd, BopMetric::kMspd,
                                                     BopMetric::kAr};
// JSON key: ar_vsd, ar_mssd, ar_mspd, ar.
const char* BopMetricKey(BopMetric metric);
// Table caption, e.g. "AR_VSD (BOP19)".
const char* BopMetricTitle(BopMetric metric);

struct MetricOptions {
  double add_fraction_of_diameter = 0.1;      // ADD(-S) passes if error < fraction * diameter
  double reproj_px = 5.0;                     // reproj(-s) passes if error < this (px)
  double rot_deg = 5.0;                       // 5cm/5deg: rotation error <= this (deg)
  double trans_mm = 50.0;                     // 5cm/5deg: translation error <= this (mm)
  double continuous_symmetry_step_deg = 1.0;  // sampling of continuous symmetries (deg)
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("add_fraction_of_diameter", add_fraction_of_diameter);
    v("reproj_px", reproj_px);
    v("rot_deg", rot_deg);
    v("trans_mm", trans_mm);
    v("continuous_symmetry_step_deg", continuous_symmetry_step_deg);
  }
};

// The ground truth to score, grouped by (scene_id, im_id, obj_id).
struct GtGroup {
  Intrinsics k;                     // the frame's cam_K
  std::vector<Rigid3d> gts;         // the object's instances in the frame, in scene_gt order
  std::vector<int> gt_ids;          // their indices in the frame's scene_gt list (BOP's gt_id)
  std::vector<double> visib_fract;  // from scene_gt_info.json; empty when the scene has none
  int inst_count = -1;              // the targets file's inst_count; -1 without a targets file
};
using GroupKey = std::tuple<int, int, int>;  // scene_id, im_id, obj_id
struct ScoringSet {
  std::map<GroupKey, GtGroup> groups;
  std::set<int> obj_ids;                 // scored objects
  std::set<int> scenes_without_gt_info;  // scenes of scored frames that scene_gt_info.json does not cover
};

// Collects the instances to score. `targets`: the (frame, object) pairs (nullptr: every frame of
// the split and every object in it). `objects`: restricts the scored objects (empty: all). IoError
// for a target frame or object not in the split, or a listed object with no instance there.
ScoringSet BuildScoringSet(const BopDataset& dataset,
                           const std::string& split,
                           const std::vector<Target>* targets,
                           const std::vector<int>& objects);

// Loads the model vertices, symmetry sets (ours and BOP's) and KD-trees of `obj_ids`.
// `symmetric_override`: when set, exactly these ids use ADD-S; otherwise those models_info
// declares symmetric.
std::map<int, MetricObject> LoadMetricObjects(const BopDataset& dataset,
                                              const std::set<int>& obj_ids,
                                              const std::optional<std::set<int>>& symmetric_override,
                                              const MetricOptions& options);

struct ObjectRecall {
  int obj_id = 0;
  bool symmetric = false;
  int instances = 0;
  std::array<int, kNumMetrics> passed{};
  double Recall(Metric metric) const;  // percent; 0 when instances == 0
};

// One scored ground-truth instance, for the per-instance CSV. The estimate is the one the ADD(-S)
// matching assigned; the errors are that pair's (NaN without an estimate). Each metric matches on
// its own, so where a frame holds several instances of the object another metric's pass flag can
// come from another estimate (as the recalls do).
struct InstanceRecord {
  int scene_id = 0, im_id = 0, obj_id = 0;
  int gt_id = 0;      // index in the frame's scene_gt list
  int est_line = -1;  // line of the estimate in the results CSV; -1: none
  double add_mm = 0, adi_mm = 0, reproj_px = 0, reproj_s_px = 0, rot_deg = 0, trans_mm = 0;
  std::array<bool, 6> passed{};                          // per Metric, as counted in the recalls
  double visib_fract = -1;                               // -1: no scene_gt_info
  bool bop_valid = false;                                // counts for the BOP metrics (visib_fract >= visib_gt_min)
  double mssd_mm = 0, mspd_px = 0;                       // NaN without an estimate or BOP metrics
  std::vector<double> vsd;                               // per tau; empty: not computed
  int mssd_passed = 0, mspd_passed = 0, vsd_passed = 0;  // thresholds (pairs for VSD) matched at
};

// One ground-truth instance: scene_id, im_id, obj_id, index in the frame's scene_gt list of the object.
using InstanceKey = std::tuple<int, int, int, int>;

struct RecallTable {
  std::vector<ObjectRecall> objects;                                     // ascending obj_id
  std::map<InstanceKey, std::array<bool, kNumMetrics>> instance_passed;  // per instance and metric
  std::vector<InstanceRecord> instances;        // every scored instance, in (scene, image, object, gt) order
  bool bop_scored = false, vsd_scored = false;  // whether the BOP metrics / VSD were computed
  std::map<int, BopCounts> bop;                 // per object, when bop_scored
  int used_estimates = 0;                       // estimates of scored (frame, object) pairs
  int ignored_estimates = 0;                    // estimates outside the scored set
  double MeanRecall(Metric metric) const;       // mean over objects
  // The object's BOP average recall (percent); nullopt when not scored, VSD not computed, or the
  // object has no valid instance.
  std::optional<double> BopRecall(int obj_id, BopMetric metric) const;
  // Mean of BopRecall over the objects that have one; nullopt when none has.
  std::optional<double> MeanBopRecall(BopMetric metric) const;
  // BOP's own dataset figure (eval_bop19_pose.py's scores["recall"]): the counts of all objects
  // pooled, i.e. recall over all valid instances rather than the mean over objects.
  std::optional<double> PooledBopRecall(BopMetric metric) const;
  int TotalInstances() const;
};

// Instances that pass `metric` in `before` and fail it in `after` (same scoring set), and how many
// passed in `before`: the refinement's losses.
struct Regressions {
  int passed_before = 0;
  int failed_after = 0;
  std::vector<InstanceKey> lost;  // the failed_after instances, ascending
  double Share() const { return passed_before > 0 ? static_cast<double>(failed_after) / passed_before : 0.0; }
};
Regressions CountRegressions(const RecallTable& before, const RecallTable& after, Metric metric);

// Scores one results file. IoError naming `source` for an estimate whose obj_id has no model.
// `bop` non-null: also the BOP 19 metrics (precondition: set.scenes_without_gt_info empty);
// `depth` non-null: with VSD.
// @param set        the instances to score (BuildScoringSet)
// @param objects    LoadMetricObjects of set.obj_ids
// @param estimates  the results file's rows
// @param source     the results file's path, for messages
RecallTable ScoreEstimates(const ScoringSet& set,
                           const std::map<int, MetricObject>& objects,
                           const ModelsInfo& models_info,
                           const std::vector<PoseEstimate>& estimates,
                           const MetricOptions& options,
                           const std::string& source,
                           const BopOptions* bop = nullptr,
                           DepthSource* depth = nullptr);

}  // namespace ppc
