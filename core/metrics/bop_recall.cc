#include "core/metrics/bop_recall.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/util/check.h"

namespace ppc {

std::vector<double> ArangeLike(double start, double step, int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(start + i * step);
  return out;
}

void BopOptions::Check() const {
  for (const std::vector<double>* list : {&mssd_th, &mspd_th, &vsd_tau, &vsd_th}) {
    PPC_CHECK(!list->empty());
    for (double th : *list) PPC_CHECK(std::isfinite(th) && th > 0.0);
  }
  PPC_CHECK_GT(vsd_delta_mm, 0.0);
  PPC_CHECK_GT(image_width, 0);
}

std::vector<int> MatchBop(const std::vector<std::vector<double>>& errors,
                          const std::vector<bool>& valid,
                          double threshold) {
  std::vector<int> matched(valid.size(), -1);
  for (size_t e = 0; e < errors.size(); ++e) {
    PPC_CHECK_EQ(errors[e].size(), valid.size());
    int best = -1;
    double best_error = threshold;
    for (size_t g = 0; g < valid.size(); ++g) {
      if (valid[g] && matched[g] < 0 && errors[e][g] < best_error) {
        best = static_cast<int>(g);
        best_error = errors[e][g];
      }
    }
    if (best >= 0) matched[static_cast<size_t>(best)] = static_cast<int>(e);
  }
  return matched;
}

namespace {

// VSD errors of every (estimate, valid instance) pair: one render per pose.
void AddVsd(const BopGroupInput& in, const BopOptions& opt, size_t num_ests, DepthSource* depth, BopGroupResult* r) {
  const cv::Mat test = depth->TestDepth(in.scene_id, in.im_id);
  const int obj_id = in.object->obj_id;
  std::vector<cv::Mat> gt_depth(in.gts.size());
  for (size_t g = 0; g < in.gts.size(); ++g) {
    if (in.valid[g]) gt_depth[g] = depth->RenderDepth(obj_id, in.gts[g], in.k, test.size());
  }
  for (size_t e = 0; e < num_ests; ++e) {
    const cv::Mat est_depth = depth->RenderDepth(obj_id, in.ests[e], in.k, test.size());
    for (size_t g = 0; g < in.gts.size(); ++g) {
      if (!in.valid[g]) continue;
      const VsdCounts c =
          ComputeVsdCounts(test, est_depth, gt_depth[g], in.k, opt.vsd_delta_mm, in.object->diameter_mm);
      r->errors[e][g].vsd = VsdErrors(c, opt.vsd_tau);
    }
  }
}

// Matches the first `n` estimates at each threshold of `ths` on the errors picked by `error`;
// adds to `tp` (per threshold) and `passed` (per instance).
template <class F>
void MatchAll(const BopGroupInput& in,
              const BopGroupResult& r,
              size_t n,
              const std::vector<double>& ths,
              F error,
              std::vector<int>* tp,
              std::vector<int>* passed) {
  for (size_t t = 0; t < ths.size(); ++t) {
    std::vector<std::vector<double>> errs(n, std::vector<double>(in.gts.size()));
    for (size_t e = 0; e < n; ++e) {
      for (size_t g = 0; g < in.gts.size(); ++g) errs[e][g] = error(r.errors[e][g]);
    }
    const std::vector<int> matched = MatchBop(errs, in.valid, ths[t]);
    tp->push_back(0);
    for (size_t g = 0; g < matched.size(); ++g) {
      if (matched[g] < 0) continue;
      ++tp->back();
      ++(*passed)[g];
    }
  }
}

}  // namespace

BopGroupResult ScoreBopGroup(const BopGroupInput& in, const BopOptions& options, DepthSource* depth) {
  options.Check();
  PPC_CHECK(in.object != nullptr);
  PPC_CHECK_EQ(in.gts.size(), in.valid.size());
  const MetricObject& o = *in.object;
  BopGroupResult r;
  r.targets = static_cast<int>(std::count(in.valid.begin(), in.valid.end(), true));
  r.errors.assign(in.ests.size(), std::vector<BopPairErrors>(in.gts.size()));
  for (size_t e = 0; e < in.ests.size(); ++e) {
    for (size_t g = 0; g < in.gts.size(); ++g) {
      r.errors[e][g].mssd_mm = MssdError(o.points, o.bop_symmetries, in.ests[e], in.gts[g]);
      r.errors[e][g].mspd_px = MspdError(in.k, o.points, o.bop_symmetries, in.ests[e], in.gts[g]);
    }
  }
  const size_t n = std::min(in.ests.size(), static_cast<size_t>(std::max(in.inst_count, 0)));
  if (depth && r.targets > 0) AddVsd(in, options, in.ests.size(), depth, &r);
  for (std::vector<int>* p : {&r.mssd_passed, &r.mspd_passed, &r.vsd_passed}) p->assign(in.gts.size(), 0);
  const double width_factor = 640.0 / options.image_width;
  MatchAll(
      in, r, n, options.mssd_th, [&](const BopPairErrors& p) { return p.mssd_mm / o.diameter_mm; }, &r.mssd_tp,
      &r.mssd_passed);
  MatchAll(
      in, r, n, options.mspd_th, [&](const BopPairErrors& p) { return width_factor * p.mspd_px; }, &r.mspd_tp,
      &r.mspd_passed);
  if (!depth) return r;
  for (size_t tau = 0; tau < options.vsd_tau.size(); ++tau) {
    // Invalid instances have no VSD; they never match (MatchBop skips them).
    auto vsd = [tau](const BopPairErrors& p) { return p.vsd.empty() ? 1e300 : p.vsd[tau]; };
    MatchAll(in, r, n, options.vsd_th, vsd, &r.vsd_tp, &r.vsd_passed);
  }
  return r;
}

void BopCounts::Add(const BopGroupResult& group) {
  auto add = [](const std::vector<int>& from, std::vector<int>* to) {
    if (to->empty()) to->assign(from.size(), 0);
    PPC_CHECK_EQ(from.size(), to->size());
    for (size_t i = 0; i < from.size(); ++i) (*to)[i] += from[i];
  };
  targets += group.targets;
  add(group.mssd_tp, &mssd_tp);
  add(group.mspd_tp, &mspd_tp);
  if (!group.vsd_tp.empty()) add(group.vsd_tp, &vsd_tp);
}

void BopCounts::Merge(const BopCounts& other) {
  BopGroupResult as_group;
  as_group.targets = other.targets;
  as_group.mssd_tp = other.mssd_tp;
  as_group.mspd_tp = other.mspd_tp;
  as_group.vsd_tp = other.vsd_tp;
  Add(as_group);
}

namespace {

std::optional<double> MeanRecall(const std::vector<int>& tp, int targets) {
  if (targets == 0 || tp.empty()) return std::nullopt;
  const double sum = std::accumulate(tp.begin(), tp.end(), 0.0);
  return 100.0 * sum / (static_cast<double>(targets) * static_cast<double>(tp.size()));
}

}  // namespace

std::optional<double> BopCounts::ArMssd() const { return MeanRecall(mssd_tp, targets); }
std::optional<double> BopCounts::ArMspd() const { return MeanRecall(mspd_tp, targets); }
std::optional<double> BopCounts::ArVsd() const { return MeanRecall(vsd_tp, targets); }

std::optional<double> BopCounts::Ar() const {
  const std::optional<double> v = ArVsd(), s = ArMssd(), p = ArMspd();
  if (!v || !s || !p) return std::nullopt;
  return (*v + *s + *p) / 3.0;
}

}  // namespace ppc
