// Options of the pose refiner (paper sec. 3, Part III "Optimization Scheme"; ARCHITECTURE.md
// "Defaults"): finite-difference steps, the three decoupled optimisers (Adam for theta_r, SGD with
// momentum for theta_l, Adam for theta_d) and their piecewise-cosine step-size schedules. The
// paper's step-size figure is not available; the defaults are those of the authors' public code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/util/enum_names.h"

namespace ppc {

// How the gradient of the estimated error is taken (one batch of critic evaluations per iteration).
enum class GradientScheme {
  kForwardRandomSign,  // one-sided differences, a random sign per parameter: 1 + 6 evaluations
  kCentral,            // central differences: 1 + 12 evaluations
};

inline const EnumNameTable<GradientScheme>& EnumNames(GradientScheme) {
  static const EnumNameTable<GradientScheme> names = {{GradientScheme::kForwardRandomSign, "forward_random_sign"},
                                                      {GradientScheme::kCentral, "central"}};
  return names;
}

// Critic evaluations per instance and iteration under `scheme` (7 or 13).
inline int EvaluationsPerIteration(GradientScheme scheme) { return scheme == GradientScheme::kCentral ? 13 : 7; }

// Which iterate refinement returns.
enum class ResultIterate {
  kLast,  // the final iterate (the paper)
  kBest,  // the iterate of lowest estimated error
};

inline const EnumNameTable<ResultIterate>& EnumNames(ResultIterate) {
  static const EnumNameTable<ResultIterate> names = {{ResultIterate::kLast, "last"}, {ResultIterate::kBest, "best"}};
  return names;
}

// A step-size multiplier over the iterations: knots (iteration_i, multiplier_i), cosine
// interpolation between consecutive knots, flat before the first and after the last knot.
struct StepSchedule {
  std::vector<double> iterations = {0.0};   // knot positions, strictly increasing
  std::vector<double> multipliers = {1.0};  // multiplier at each knot (> 0)

  // The multiplier at (0-based) iteration `it`.
  double At(double it) const;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("iterations", iterations);
    v("multipliers", multipliers);
  }
};

// Adam (Kingma & Ba) for one parameter block: base step, moment decay rates, epsilon.
struct AdamOptions {
  double step = 0.1;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
  StepSchedule schedule;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("step", step);
    v("beta1", beta1);
    v("beta2", beta2);
    v("epsilon", epsilon);
    v("schedule", schedule);
  }
};

// SGD with momentum (PyTorch form: v = mu v + g; theta -= step v).
struct MomentumSgdOptions {
  double step = 1.0;
  double momentum = 0.5;
  StepSchedule schedule;
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("step", step);
    v("momentum", momentum);
    v("schedule", schedule);
  }
};

struct RefineOptions {
  int iterations = 100;                                          // gradient steps (paper: 100)
  GradientScheme gradient = GradientScheme::kForwardRandomSign;  // forward_random_sign or central
  double fd_step_rotation = 0.01;                                // rad, theta_r
  double fd_step_lateral_px = 1.0;                               // px of the reference patch, theta_l
  double fd_step_log_depth = 0.005;                              // theta_d (log depth ratio)
  StepSchedule fd_schedule;  // multiplier of all three fd steps over the iterations (default flat 1)
  AdamOptions rotation = DefaultRotation();
  MomentumSgdOptions lateral;  // step 1 px, momentum 0.5, flat
  AdamOptions depth = DefaultDepth();
  ResultIterate result = ResultIterate::kLast;  // last (the paper) or best
  double zoom_scale = 1.2;                      // window side / projected diameter
  int reference_patch_size = 512;               // N of the patch theta_l and errors are measured in
  bool symmetric_twin = true;                   // symmetric objects: refine the twin too, keep the better
  bool correct_negative_depth = true;           // paper appendix: t -> -t, R -> Rz(180 deg) R
  uint64_t seed = 0;                            // base seed of the random difference signs

  void Check() const;
  static AdamOptions DefaultRotation();
  static AdamOptions DefaultDepth();
  template <class V>
  void VisitFields(V& v) {
    v("iterations", iterations);
    v("gradient", gradient);
    v("fd_step_rotation", fd_step_rotation);
    v("fd_step_lateral_px", fd_step_lateral_px);
    v("fd_step_log_depth", fd_step_log_depth);
    v("fd_schedule", fd_schedule);
    v("rotation", rotation);
    v("lateral", lateral);
    v("depth", depth);
    v("result", result);
    v("zoom_scale", zoom_scale);
    v("reference_patch_size", reference_patch_size);
    v("symmetric_twin", symmetric_twin);
    v("correct_negative_depth", correct_negative_depth);
    v("seed", seed);
  }
};

}  // namespace ppc
