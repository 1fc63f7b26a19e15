#include "core/metrics/recall.h"

#include <algorithm>
#include <numeric>

#include "core/io/mesh.h"
#include "core/util/check.h"
#include "core/util/errors.h"

namespace ppc {

const char* MetricKey(Metric metric) {
  switch (metric) {
    case Metric::kAddS:
      return "add_s_0.1d";
    case Metric::kAdd:
      return "add_0.1d";
    case Metric::kReproj:
      return "reproj_5px";
    case Metric::kReprojS:
      return "reproj_s_5px";
    case Metric::kCm5Deg5:
      return "cm5_deg5";
    case Metric::kCm5Deg5S:
      return "cm5_deg5_s";
  }
  return "";
}

const char* MetricTitle(Metric metric) {
  switch (metric) {
    case Metric::kAddS:
      return "ADD(-S)-0.1d";
    case Metric::kAdd:
      return "ADD-0.1d";
    case Metric::kReproj:
      return "reproj-5px";
    case Metric::kReprojS:
      return "reproj-s-5px";
    case Metric::kCm5Deg5:
      return "5cm/5deg";
    case Metric::kCm5Deg5S:
      return "5cm/5deg-s";
  }
  return "";
}

const char* BopMetricKey(BopMetric metric) {
  switch (metric) {
    case BopMetric::kVsd:
      return "ar_vsd";
    case BopMetric::kMssd:
      return "ar_mssd";
    case BopMetric::kMspd:
      return "ar_mspd";
    case BopMetric::kAr:
      return "ar";
  }
  return "";
}

const char* BopMetricTitle(BopMetric metric) {
  switch (metric) {
    case BopMetric::kVsd:
      return "AR_VSD (BOP19)";
    case BopMetric::kMssd:
      return "AR_MSSD (BOP19)";
    case BopMetric::kMspd:
      return "AR_MSPD (BOP19)";
    case BopMetric::kAr:
      return "AR (BOP19)";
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

void AddGroup(const Scene& scene, int im_id, int obj_id, int inst_count, ScoringSet* set) {
  GtGroup group;
  group.k = scene.camera.at(im_id).k;
  group.inst_count = inst_count;
  const auto info = scene.gt_info.find(im_id);
  const std::vector<GtInstance>& gts = scene.gt.at(im_id);
  for (size_t i = 0; i < gts.size(); ++i) {
    if (gts[i].obj_id != obj_id) continue;
    group.gts.push_back(gts[i].cam_from_model);
    group.gt_ids.push_back(static_cast<int>(i));
    if (info != scene.gt_info.end()) group.visib_fract.push_back(info->second.at(i).visib_fract);
  }
  if (group.gts.empty()) return;
  if (info == scene.gt_info.end()) set->scenes_without_gt_info.insert(scene.scene_id);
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
      AddGroup(scene, t.im_id, t.obj_id, t.inst_count, &set);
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
          if (scored(obj_id)) AddGroup(scene, im_id, obj_id, -1, &set);
        }
      }
    }
  }
  for (int obj_id : wanted) {
    if (!set.obj_ids.count(obj_id)) {
      throw IoError("object " + std::to_string(obj_id) + " has no ground-truth instance in the target frames of " +
                    dataset.root() + "/" + split + "; is --obj right?");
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
    o.bop_symmetries = BopSymmetryTransforms(info);
    o.tree = std::make_shared<PointKdTree>(o.points);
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

namespace {

std::optional<double> ArOf(const BopCounts& c, BopMetric metric) {
  switch (metric) {
    case BopMetric::kVsd:
      return c.ArVsd();
    case BopMetric::kMssd:
      return c.ArMssd();
    case BopMetric::kMspd:
      return c.ArMspd();
    case BopMetric::kAr:
      return c.Ar();
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> RecallTable::BopRecall(int obj_id, BopMetric metric) const {
  const auto it = bop.find(obj_id);
  if (it == bop.end()) return std::nullopt;
  return ArOf(it->second, metric);
}

std::optional<double> RecallTable::PooledBopRecall(BopMetric metric) const {
  if (!bop_scored) return std::nullopt;
  BopCounts pooled;
  for (const auto& [obj_id, counts] : bop) pooled.Merge(counts);
  return ArOf(pooled, metric);
}

std::optional<double> RecallTable::MeanBopRecall(BopMetric metric) const {
  double sum = 0.0;
  int count = 0;
  for (const ObjectRecall& o : objects) {
    if (const std::optional<double> r = BopRecall(o.obj_id, metric)) {
      sum += *r;
      ++count;
    }
  }
  if (count == 0) return std::nullopt;
  return sum / count;
}

int RecallTable::TotalInstances() const {
  int n = 0;
  for (const ObjectRecall& o : objects) n += o.instances;
  return n;
}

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

}  // namespace ppc
