#include "eval/refine_rows.h"

#include <limits>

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

double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}

}  // namespace ppc
