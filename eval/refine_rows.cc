#include "eval/refine_rows.h"

#include <algorithm>
#include <limits>
#include <map>

namespace ppc {

int NearestGt(const std::vector<GtInstance>& gts, int obj_id, const Rigid3d& proposal) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < gts.size(); ++i) {
    if (gts[i].obj_id != obj_id) continue;
    const double d = proposal.AllFinite() ? (gts[i].cam_from_model.translation - proposal.translation).norm() : 0.0;
    if (best < 0 || d < best_d) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

double ProposalTime(const std::vector<PoseEstimate>& proposals, const std::vector<size_t>& rows, bool* differ) {
  double t = proposals[rows.front()].time_s;
  for (const size_t row : rows) {
    const double ti = proposals[row].time_s;
    if (ti < 0 || t < 0) return -1.0;
    *differ = *differ || ti != t;
    t = std::max(t, ti);
  }
  return t;
}

std::vector<std::pair<std::pair<int, int>, std::vector<size_t>>> GroupRowsByFrame(
    const std::vector<PoseEstimate>& proposals, const std::vector<size_t>& rows) {
  std::vector<std::pair<std::pair<int, int>, std::vector<size_t>>> groups;
  std::map<std::pair<int, int>, size_t> index;
  for (const size_t i : rows) {
    const std::pair<int, int> key{proposals[i].scene_id, proposals[i].im_id};
    const auto [it, added] = index.emplace(key, groups.size());
    if (added) groups.emplace_back(key, std::vector<size_t>{});
    groups[it->second].second.push_back(i);
  }
  return groups;
}

double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}

}  // namespace ppc
