#include "core/refine/refine_options.h"

#include <cmath>

#include "core/refine/critic_error_options.h"
#include "core/refine/edge_check_options.h"
#include "core/util/check.h"

namespace ppc {

double StepSchedule::At(double it) const {
  if (it <= iterations.front()) return multipliers.front();
  for (size_t i = 1; i < iterations.size(); ++i) {
    if (it < iterations[i]) {
      const double s = (it - iterations[i - 1]) / (iterations[i] - iterations[i - 1]);
      const double w = 0.5 * (1.0 - std::cos(M_PI * s));  // 0 at the left knot, 1 at the right
      return (1.0 - w) * multipliers[i - 1] + w * multipliers[i];
    }
  }
  return multipliers.back();
}

void StepSchedule::Check() const {
  PPC_CHECK_MSG(!iterations.empty(), "a schedule needs at least one knot");
  PPC_CHECK_EQ(iterations.size(), multipliers.size());
  for (size_t i = 0; i < iterations.size(); ++i) {
    PPC_CHECK_GT(multipliers[i], 0.0);
    if (i > 0) PPC_CHECK_GT(iterations[i], iterations[i - 1]);
  }
}

void AdamOptions::Check() const {
  PPC_CHECK_GT(step, 0.0);
  PPC_CHECK_GE(beta1, 0.0);
  PPC_CHECK_LT(beta1, 1.0);
  PPC_CHECK_GE(beta2, 0.0);
  PPC_CHECK_LT(beta2, 1.0);
  PPC_CHECK_GT(epsilon, 0.0);
  schedule.Check();
}

void MomentumSgdOptions::Check() const {
  PPC_CHECK_GT(step, 0.0);
  PPC_CHECK_GE(momentum, 0.0);
  PPC_CHECK_LT(momentum, 1.0);
  schedule.Check();
}

AdamOptions RefineOptions::DefaultRotation() {
  AdamOptions o;
  o.step = 0.13;
  o.beta1 = 0.6;
  o.beta2 = 0.9;
  o.schedule.iterations = {0.0, 50.0};
  o.schedule.multipliers = {1.0, 0.03};
  return o;
}

AdamOptions RefineOptions::DefaultDepth() {
  AdamOptions o;
  o.step = 0.03;
  o.beta1 = 0.4;
  o.beta2 = 0.9;
  o.schedule.iterations = {0.0, 50.0, 100.0};
  o.schedule.multipliers = {0.5, 0.5, 0.01};
  return o;
}

void RefineOptions::Check() const {
  PPC_CHECK_GE(iterations, 0);
  PPC_CHECK_LE(iterations, 100000);
  PPC_CHECK_GT(fd_step_rotation, 0.0);
  PPC_CHECK_GT(fd_step_lateral_px, 0.0);
  PPC_CHECK_GT(fd_step_log_depth, 0.0);
  fd_schedule.Check();
  rotation.Check();
  lateral.Check();
  depth.Check();
  PPC_CHECK_GT(zoom_scale, 0.0);
  PPC_CHECK_GT(reference_patch_size, 0);
  PPC_CHECK_LE(reference_patch_size, 4096);
}

void CriticErrorOptions::Check() const {
  PPC_CHECK_GE(render_size, 0);
  PPC_CHECK_GT(max_batch, 0);
  PPC_CHECK_GT(pipeline_min_chunk, 0);
  PPC_CHECK_GE(intra_op_threads, 0);
  PPC_CHECK_MSG(IsTestViewCount(test_views), "critic.test_views: 1, 2, 4 or 8");
  PPC_CHECK_MSG(colour_match == "auto" || IsColourMatchMode(colour_match),
                "critic.colour_match '" << colour_match << "': auto, off, gain or affine");
}

void EdgeCheckOptions::Check() const {
  PPC_CHECK_MSG(tolerance_px >= 0, "edge_check.tolerance_px: >= 0");
  PPC_CHECK_MSG(32 <= patch_size && patch_size <= 2048, "edge_check.patch_size: 32..2048");
  PPC_CHECK_MSG(zoom_scale > 0 && zoom_scale <= 10, "edge_check.zoom_scale: (0, 10]");
  PPC_CHECK_MSG(0 < canny_low && canny_low <= canny_high, "edge_check.canny_low / canny_high: 0 < low <= high");
  PPC_CHECK_MSG(max_distance_px > 0, "edge_check.max_distance_px: > 0");
  PPC_CHECK_MSG(orientation_bins == 0 || (3 <= orientation_bins && orientation_bins <= 36),
                "edge_check.orientation_bins: 0 (any direction) or 3..36");
}

}  // namespace ppc
