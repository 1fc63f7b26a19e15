#include "core/metrics/recall.h"

#include <algorithm>
#include <numeric>

#include "core/io/mesh.h"
#include "core/util/check.h"
#include "core/util/errors.h"

namespace ppc {

const char* MetricKey(Metric metric) {
  switch (metric) {
    case Metric::kAddS: return "add_s_0.1d";
    case Metric::kAdd: return "add_0.1d";
    case Metric::kReproj: return "reproj_5px";
    case Metric::kReprojS: return "reproj_s_5px";
    case Metric::kCm5Deg5: return "cm5_deg5";
    case Metric::kCm5Deg5S: return "cm5_deg5_s";
  }
  return "";
}

const char* MetricTitle(Metric metric) {
  switch (metric) {
    case Metric::kAddS: return "ADD(-S)-0.1d";
    case Metric::kAdd: return "ADD-0.1d";
    case Metric::kReproj: return "reproj-5px";
    case Metric::kReprojS: return "reproj-s-5px";
    case Metric::kCm5Deg5: return "5cm/5deg";
    case Metric::kCm5Deg5S: return "5cm/5deg-s";
  }
  return "";
}

void MetricOptions::Check() const {
  PPC_CHECK_GT(add_fraction_of_diameter, 0.0);
  PPC_CHECK_GT(reproj_px, 0.0);
  PPC_CHECK_GT(rot_deg, 0.0);
  PPC_CHECK_GT(trans_mm, 0.0);
  PPC_CHECK_GT(continuous_symmetry_step_deg, 0.0);
  PPC_CHECK_LE(continuous_symmetry_step_deg, 1.0);  // the definitions ask for 1 degree or finer
}

namespace {

std::string FrameText(int scene_id, int im_id) {
  return "scene " + std::to_string(scene_id) + ", image " + std::to_string(im_id);
}

void AddGroup(const Scene& scene, int im_id, int obj_id, ScoringSet* set) {
  GtGroup group;
  group.k = scene.camera.at(im_id).k;
  for (const GtInstance& g : scene.gt.at(im_id)) {
    if (g.obj_id == obj_id) group.gts.push_back(g.cam_from_model);
  }
  if (group.gts.empty()) return;
  set->groups[{scene.scene_id, im_id, obj_id}] = std::move(group);
  set->obj_ids.insert(obj_id);
}

}  // namespace

ScoringSet BuildScoringSet(const BopDataset& dataset,
                           const std::string& split,
                           const std::vector<Target>* targets,
                           const std::vector<int>& objects) {
  const std::set<int> wanted(objects.begin(), objects.end());
  for (int obj_id : wanted) dataset.object_info(obj_id);
  auto scored = [&](int obj_id) { return wanted.empty() || wanted.count(obj_id) > 0; };
  ScoringSet set;
  if (targets) {
    for (const Target& t : *targets) {
      if (!scored(t.obj_id)) continue;
      const Scene& scene = dataset.LoadScene(split, t.scene_id);
      if (!scene.gt.count(t.im_id)) {
        throw IoError("target (" + FrameText(t.scene_id, t.im_id) + ", object " + std::to_string(t.obj_id) +
                      "): the frame is not in " + dataset.SceneDir(split, t.scene_id) +
                      "/scene_gt.json; do --targets and --split belong together?");
      }
      const size_t before = set.groups.size();
      AddGroup(scene, t.im_id, t.obj_id, &set);
      if (set.groups.size() == before && !set.groups.count({t.scene_id, t.im_id, t.obj_id})) {
        throw IoError("target (" + FrameText(t.scene_id, t.im_id) + ", object " + std::to_string(t.obj_id) +
                      "): the frame has no ground-truth instance of the object");
      }
    }
  } else {
    for (int scene_id : dataset.SceneIds(split)) {
      const Scene& scene = dataset.LoadScene(split, scene_id);
      for (const auto& [im_id, gts] : scene.gt) {
        std::set<int> in_frame;
        for (const GtInstance& g : gts) in_frame.insert(g.obj_id);
        for (int obj_id : in_frame) {
          if (scored(obj_id)) AddGroup(scene, im_id, obj_id, &set);
        }
      }
    }
  }
  for (int obj_id : wanted) {
    if (!set.obj_ids.count(obj_id)) {
      throw IoError("object " + std::to_string(obj_id) + " has no ground-truth instance in the target frames of " +
                    dataset.root() + "/" + split + "; is --objects right?");
    }
  }
  if (set.groups.empty()) throw IoError("no ground-truth instance to score in " + dataset.root() + "/" + split);
  return set;
}

std::map<int, MetricObject> LoadMetricObjects(const BopDataset& dataset,
                                              const std::set<int>& obj_ids,
                                              const std::optional<std::set<int>>& symmetric_override,
                                              const MetricOptions& options) {
  options.Check();
  std::map<int, MetricObject> out;
  for (int obj_id : obj_ids) {
    const ObjectInfo& info = dataset.object_info(obj_id);
    MetricObject o;
    o.obj_id = obj_id;
    o.diameter_mm = info.diameter_mm;
    o.symmetric = symmetric_override ? symmetric_override->count(obj_id) > 0 : info.IsSymmetric();
    o.points = LoadMesh(dataset.ModelPath(obj_id)).vertices.cast<double>();
    o.symmetries = info.SymmetryTransforms(options.continuous_symmetry_step_deg);
    if (o.symmetric) o.tree = std::make_shared<PointKdTree>(o.points);
    out[obj_id] = std::move(o);
  }
  return out;
}

double ObjectRecall::Recall(Metric metric) const {
  return instances == 0 ? 0.0 : 100.0 * passed[static_cast<int>(metric)] / instances;
}

double RecallTable::MeanRecall(Metric metric) const {
  if (objects.empty()) return 0.0;
  double sum = 0.0;
  for (const ObjectRecall& o : objects) sum += o.Recall(metric);
  return sum / static_cast<double>(objects.size());
}

int RecallTable::TotalInstances() const {
  int n = 0;
  for (const ObjectRecall& o : objects) n += o.instances;
  return n;
}

namespace {

struct PairErrors {
  std::array<double, kNumMetrics> error;
  std::array<bool, kNumMetrics> pass;
};

PairErrors EvaluatePair(const MetricObject& o, const Intrinsics& k, const Rigid3d& est, const Rigid3d& gt,
                        const MetricOptions& opt) {
  PairErrors e;
  const double add_limit = opt.add_fraction_of_diameter * o.diameter_mm;
  e.error[1] = AddError(o.points, est, gt);
  e.error[0] = o.symmetric ? AddSError(*o.tree, o.points, est, gt) : e.error[1];
  e.error[2] = ReprojError(k, o.points, est, gt);
  e.error[3] = o.symmetries.size() == 1 ? e.error[2] : ReprojSError(k, o.points, o.symmetries, est, gt);
  const DegMmVerdict plain = DegMmCheck({Rigid3d()}, est, gt, opt.rot_deg, opt.trans_mm);
  const DegMmVerdict sym = DegMmCheck(o.symmetries, est, gt, opt.rot_deg, opt.trans_mm);
  e.error[4] = plain.score;
  e.error[5] = sym.score;
  e.pass = {e.error[0] < add_limit, e.error[1] < add_limit, e.error[2] < opt.reproj_px,
            e.error[3] < opt.reproj_px, plain.pass, sym.pass};
  return e;
}

// Greedy matching of one (frame, object) group for every metric; adds the passes to `passed`.
// `gt_passed[j][m]`: ground truth j was matched by an estimate passing metric m.
void MatchGroup(const std::vector<std::vector<PairErrors>>& errors,
                size_t num_gt,
                std::array<int, kNumMetrics>* passed,
                std::vector<std::array<bool, kNumMetrics>>* gt_passed) {
  gt_passed->assign(num_gt, std::array<bool, kNumMetrics>{});
  for (int m = 0; m < kNumMetrics; ++m) {
    std::vector<bool> taken(num_gt, false);
    for (const std::vector<PairErrors>& row : errors) {
      int best = -1;
      for (size_t j = 0; j < num_gt; ++j) {
        if (!taken[j] && (best < 0 || row[j].error[m] < row[best].error[m])) best = static_cast<int>(j);
      }
      taken[best] = true;
      if (row[best].pass[m]) {
        ++(*passed)[m];
        (*gt_passed)[static_cast<size_t>(best)][static_cast<size_t>(m)] = true;
      }
    }
  }
}

}  // namespace

Regressions CountRegressions(const RecallTable& before, const RecallTable& after, Metric metric) {
  const size_t m = static_cast<size_t>(metric);
  Regressions r;
  for (const auto& [key, pass] : before.instance_passed) {
    if (!pass[m]) continue;
    ++r.passed_before;
    const auto it = after.instance_passed.find(key);
    PPC_CHECK_MSG(it != after.instance_passed.end(), "CountRegressions: tables of different scoring sets");
    if (!it->second[m]) {
      ++r.failed_after;
      r.lost.push_back(key);
    }
  }
  return r;
}

RecallTable ScoreEstimates(const ScoringSet& set,
                           const std::map<int, MetricObject>& objects,
                           const ModelsInfo& models_info,
                           const std::vector<PoseEstimate>& estimates,
                           const MetricOptions& options,
                           const std::string& source) {
  options.Check();
  RecallTable table;
  std::map<GroupKey, std::vector<int>> by_group;
  for (size_t i = 0; i < estimates.size(); ++i) {
    const PoseEstimate& e = estimates[i];
    if (!models_info.count(e.obj_id)) {
      throw IoError(source + ": " + FrameText(e.scene_id, e.im_id) + ": field 'obj_id': object " +
                    std::to_string(e.obj_id) + " has no model in the dataset's models_info.json");
    }
    const GroupKey key{e.scene_id, e.im_id, e.obj_id};
    if (set.groups.count(key)) {
      by_group[key].push_back(static_cast<int>(i));
      ++table.used_estimates;
    } else {
      ++table.ignored_estimates;
    }
  }
  std::map<int, ObjectRecall> per_object;
  for (int obj_id : set.obj_ids) {
    per_object[obj_id].obj_id = obj_id;
    per_object[obj_id].symmetric = objects.at(obj_id).symmetric;
  }
  for (const auto& [key, group] : set.groups) {
    const int obj_id = std::get<2>(key);
    ObjectRecall& rec = per_object[obj_id];
    rec.instances += static_cast<int>(group.gts.size());
    std::vector<int> order = by_group.count(key) ? by_group.at(key) : std::vector<int>();
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return estimates[a].score > estimates[b].score; });
    order.resize(std::min(order.size(), group.gts.size()));
    std::vector<std::vector<PairErrors>> errors;
    for (int i : order) {
      errors.emplace_back();
      for (const Rigid3d& gt : group.gts) {
        errors.back().push_back(EvaluatePair(objects.at(obj_id), group.k, estimates[i].cam_from_model, gt, options));
      }
    }
    std::vector<std::array<bool, kNumMetrics>> gt_passed;
    MatchGroup(errors, group.gts.size(), &rec.passed, &gt_passed);
    for (size_t j = 0; j < gt_passed.size(); ++j) {
      table.instance_passed[{std::get<0>(key), std::get<1>(key), obj_id, static_cast<int>(j)}] = gt_passed[j];
    }
  }
  for (auto& [obj_id, rec] : per_object) table.objects.push_back(rec);
  return table;
}

}  // namespace ppc
