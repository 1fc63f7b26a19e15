// ScoreEstimates (declared in recall.h): per (frame, object) group the paper's metrics with their
// per-metric greedy matching, the BOP 19 metrics (bop_recall.h), and the per-instance records.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/metrics/recall.h"
#include "core/util/check.h"
#include "core/util/errors.h"

namespace ppc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct PairErrors {
  std::array<double, kNumMetrics> error;  // the matching scores of each Metric
  std::array<bool, kNumMetrics> pass;
  double adi_mm = 0.0;
  DegMmError deg_mm;
};

PairErrors EvaluatePair(
    const MetricObject& o, const Intrinsics& k, const Rigid3d& est, const Rigid3d& gt, const MetricOptions& opt) {
  PairErrors e;
  const double add_limit = opt.add_fraction_of_diameter * o.diameter_mm;
  e.error[1] = AddError(o.points, est, gt);
  e.adi_mm = AddSError(*o.tree, o.points, est, gt);
  e.error[0] = o.symmetric ? e.adi_mm : e.error[1];
  e.error[2] = ReprojError(k, o.points, est, gt);
  e.error[3] = o.symmetries.size() == 1 ? e.error[2] : ReprojSError(k, o.points, o.symmetries, est, gt);
  const DegMmVerdict plain = DegMmCheck({Rigid3d()}, est, gt, opt.rot_deg, opt.trans_mm);
  const DegMmVerdict sym = DegMmCheck(o.symmetries, est, gt, opt.rot_deg, opt.trans_mm);
  e.error[4] = plain.score;
  e.error[5] = sym.score;
  e.deg_mm = RotTransError(est, gt);
  e.pass = {e.error[0] < add_limit,
            e.error[1] < add_limit,
            e.error[2] < opt.reproj_px,
            e.error[3] < opt.reproj_px,
            plain.pass,
            sym.pass};
  return e;
}

// Greedy matching of one (frame, object) group for every metric; adds the passes to `passed`.
// `gt_passed[j][m]`: ground truth j was matched by an estimate passing metric m; `add_match[j]`:
// the estimate (row of `errors`) the ADD(-S) matching gave instance j, -1 for none.
void MatchGroup(const std::vector<std::vector<PairErrors>>& errors,
                size_t num_gt,
                std::array<int, kNumMetrics>* passed,
                std::vector<std::array<bool, kNumMetrics>>* gt_passed,
                std::vector<int>* add_match) {
  gt_passed->assign(num_gt, std::array<bool, kNumMetrics>{});
  add_match->assign(num_gt, -1);
  for (int m = 0; m < kNumMetrics; ++m) {
    std::vector<bool> taken(num_gt, false);
    for (size_t e = 0; e < errors.size(); ++e) {
      const std::vector<PairErrors>& row = errors[e];
      int best = -1;
      for (size_t j = 0; j < num_gt; ++j) {
        if (!taken[j] && (best < 0 || row[j].error[m] < row[best].error[m])) best = static_cast<int>(j);
      }
      taken[best] = true;
      if (m == 0) (*add_match)[static_cast<size_t>(best)] = static_cast<int>(e);
      if (row[best].pass[m]) {
        ++(*passed)[m];
        (*gt_passed)[static_cast<size_t>(best)][static_cast<size_t>(m)] = true;
      }
    }
  }
}

// What one group needs besides the ground truth: the estimates in score order.
struct GroupContext {
  GroupKey key;
  const GtGroup* group = nullptr;
  const MetricObject* object = nullptr;
  std::vector<const PoseEstimate*> ordered;  // every estimate of the group, highest score first
};

BopGroupResult ScoreBop(const GroupContext& c, size_t num_ests, const BopOptions& bop, DepthSource* depth) {
  BopGroupInput in;
  in.object = c.object;
  std::tie(in.scene_id, in.im_id, std::ignore) = c.key;
  in.k = c.group->k;
  in.gts = c.group->gts;
  for (double v : c.group->visib_fract) in.valid.push_back(v >= bop.visib_gt_min);
  const int valid = static_cast<int>(std::count(in.valid.begin(), in.valid.end(), true));
  in.inst_count = c.group->inst_count >= 0 ? c.group->inst_count : valid;
  const size_t n = std::max(num_ests, std::min(c.ordered.size(), static_cast<size_t>(in.inst_count)));
  for (size_t i = 0; i < n; ++i) in.ests.push_back(c.ordered[i]->cam_from_model);
  return ScoreBopGroup(in, bop, depth);
}

// The group's instance records; `add_match` as MatchGroup's, `bop` null without BOP metrics.
void AddRecords(const GroupContext& c,
                const std::vector<std::vector<PairErrors>>& errors,
                const std::vector<std::array<bool, kNumMetrics>>& gt_passed,
                const std::vector<int>& add_match,
                const BopGroupResult* bop,
                double visib_gt_min,
                RecallTable* table) {
  for (size_t j = 0; j < c.group->gts.size(); ++j) {
    InstanceRecord r;
    std::tie(r.scene_id, r.im_id, r.obj_id) = c.key;
    r.gt_id = c.group->gt_ids[j];
    r.passed = gt_passed[j];
    if (!c.group->visib_fract.empty()) r.visib_fract = c.group->visib_fract[j];
    r.bop_valid = bop && r.visib_fract >= visib_gt_min;
    r.add_mm = r.adi_mm = r.reproj_px = r.reproj_s_px = r.rot_deg = r.trans_mm = r.mssd_mm = r.mspd_px = kNaN;
    const int e = add_match[j];
    if (e >= 0) {
      const PairErrors& p = errors[static_cast<size_t>(e)][j];
      r.est_line = c.ordered[static_cast<size_t>(e)]->line_no;
      r.add_mm = p.error[1];
      r.adi_mm = p.adi_mm;
      r.reproj_px = p.error[2];
      r.reproj_s_px = p.error[3];
      r.rot_deg = p.deg_mm.rot_deg;
      r.trans_mm = p.deg_mm.trans_mm;
      if (bop) {
        const BopPairErrors& b = bop->errors[static_cast<size_t>(e)][j];
        r.mssd_mm = b.mssd_mm;
        r.mspd_px = b.mspd_px;
        r.vsd = b.vsd;
      }
    }
    if (bop) {
      r.mssd_passed = bop->mssd_passed[j];
      r.mspd_passed = bop->mspd_passed[j];
      r.vsd_passed = bop->vsd_passed[j];
    }
    table->instances.push_back(std::move(r));
  }
}

void ScoreGroup(const GroupContext& c,
                const MetricOptions& options,
                const BopOptions* bop,
                DepthSource* depth,
                ObjectRecall* rec,
                RecallTable* table) {
  const GtGroup& group = *c.group;
  rec->instances += static_cast<int>(group.gts.size());
  const size_t k = std::min(c.ordered.size(), group.gts.size());
  std::vector<std::vector<PairErrors>> errors;
  for (size_t i = 0; i < k; ++i) {
    errors.emplace_back();
    for (const Rigid3d& gt : group.gts) {
      errors.back().push_back(EvaluatePair(*c.object, group.k, c.ordered[i]->cam_from_model, gt, options));
    }
  }
  std::vector<std::array<bool, kNumMetrics>> gt_passed;
  std::vector<int> add_match;
  MatchGroup(errors, group.gts.size(), &rec->passed, &gt_passed, &add_match);
  for (size_t j = 0; j < gt_passed.size(); ++j) {
    table->instance_passed[{std::get<0>(c.key), std::get<1>(c.key), std::get<2>(c.key), static_cast<int>(j)}] =
        gt_passed[j];
  }
  std::optional<BopGroupResult> b;
  if (bop) {
    b = ScoreBop(c, k, *bop, depth);
    table->bop[std::get<2>(c.key)].Add(*b);
  }
  AddRecords(c, errors, gt_passed, add_match, b ? &*b : nullptr, bop ? bop->visib_gt_min : 0.0, table);
}

}  // namespace

RecallTable ScoreEstimates(const ScoringSet& set,
                           const std::map<int, MetricObject>& objects,
                           const ModelsInfo& models_info,
                           const std::vector<PoseEstimate>& estimates,
                           const MetricOptions& options,
                           const std::string& source,
                           const BopOptions* bop,
                           DepthSource* depth) {
  options.Check();
  if (bop) bop->Check();
  PPC_CHECK_MSG(!bop || set.scenes_without_gt_info.empty(), "ScoreEstimates: BOP metrics need scene_gt_info");
  RecallTable table;
  table.bop_scored = bop != nullptr;
  table.vsd_scored = bop != nullptr && depth != nullptr;
  std::map<GroupKey, std::vector<const PoseEstimate*>> by_group;
  for (const PoseEstimate& e : estimates) {
    if (!models_info.count(e.obj_id)) {
      const std::string frame = "scene " + std::to_string(e.scene_id) + ", image " + std::to_string(e.im_id);
      const std::string record = e.line_no > 0 ? "line " + std::to_string(e.line_no) + " (" + frame + ")" : frame;
      throw IoError(source + ": " + record + ": field 'obj_id': object " + std::to_string(e.obj_id) +
                    " has no model in the dataset's models_info.json");
    }
    const GroupKey key{e.scene_id, e.im_id, e.obj_id};
    if (set.groups.count(key)) {
      by_group[key].push_back(&e);
      ++table.used_estimates;
    } else {
      ++table.ignored_estimates;
    }
  }
  std::map<int, ObjectRecall> per_object;
  for (int obj_id : set.obj_ids) {
    per_object[obj_id].obj_id = obj_id;
    per_object[obj_id].symmetric = objects.at(obj_id).symmetric;
    if (bop) table.bop[obj_id];
  }
  for (const auto& [key, group] : set.groups) {
    GroupContext c{key, &group, &objects.at(std::get<2>(key)), by_group[key]};
    std::stable_sort(c.ordered.begin(), c.ordered.end(),
                     [](const PoseEstimate* a, const PoseEstimate* b) { return a->score > b->score; });
    ScoreGroup(c, options, bop, depth, &per_object[std::get<2>(key)], &table);
  }
  for (auto& [obj_id, rec] : per_object) table.objects.push_back(rec);
  return table;
}

}  // namespace ppc
