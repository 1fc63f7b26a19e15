// The pose refiner of the paper (sec. 3, Part III): minimises J(theta) locally from the proposal
// theta_0 with finite-difference gradients and decoupled optimisers (Adam for theta_r and theta_d,
// SGD with momentum for theta_l) under piecewise-cosine step schedules (RefineOptions).
// Symmetric objects are refined from the proposal and from its symmetric twin; the run with the
// lower estimated error is kept. Negative-depth proposals are corrected first (paper appendix).
// A proposal that cannot be refined (non-finite, outside the image, error function failing) is
// passed through unchanged with a warning and a status, never an exception.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "core/refine/error_function.h"
#include "core/refine/proposal.h"
#include "core/refine/refine_options.h"

namespace ppc {

// What the refiner needs to know about the object besides its error function.
struct ObjectModel {
  double diameter_mm = 0.0;               // models_info diameter
  std::optional<Rigid3d> symmetric_twin;  // model_from_model (SymmetricTwin()); none if asymmetric
};

// One proposal to refine in one observed image.
struct RefineProblem {
  Rigid3d proposal;           // cam_from_model, mm
  Intrinsics k;               // full-image intrinsics
  int width = 0, height = 0;  // observed image size, px
  ObjectModel object;
  ErrorFunction* error = nullptr;  // J for this observation and object; not owned
};

struct RefineStats {
  RefineStatus status = RefineStatus::kOk;
  bool depth_corrected = false;   // the proposal had negative depth and was corrected
  bool used_twin = false;         // the symmetric twin's run was kept
  int iterations = 0;             // gradient steps taken
  int evaluations = 0;            // poses evaluated (all runs)
  double time_s = 0.0;            // wall time of the (joint) refinement this problem was part of
  double error_time_s = 0.0;      // of which inside the error functions
  double initial_error = -1.0;    // estimated error of the (corrected) proposal, px; -1 if unknown
  double final_error = -1.0;      // estimated error of the returned pose, px
  std::vector<double> errors;     // estimated error of the kept run's iterate at each iteration
  std::vector<Rigid3d> iterates;  // the kept run's pose at each iteration, then the final pose
};

struct RefineResult {
  Rigid3d cam_from_model;  // refined pose (the proposal itself if status != kOk)
  RefineStats stats;
};

class Refiner {
 public:
  explicit Refiner(const RefineOptions& options);

  // Refines all problems jointly: each iteration evaluates every run's stencil through
  // EvaluateJointly, so error functions sharing a backend are batched (one render batch and one
  // forward pass per iteration). The random difference signs of problem i are seeded by
  // DeriveSeed(options.seed, seed_key, i, run), so a run is reproducible given (seed_key, i).
  std::vector<RefineResult> RefineMany(const std::vector<RefineProblem>& problems, uint64_t seed_key = 0);

  // (key0, key1) of one problem's random stream.
  using SeedKey = std::pair<uint64_t, uint64_t>;

  // As above, but problem i's runs are seeded by DeriveSeed(options.seed, seed_keys[i].first,
  // seed_keys[i].second, run): a problem's result then does not depend on its position in the
  // batch or on the other problems (sharded refinement keys it by frame and row, docs/scaling.md).
  // Precondition: seed_keys.size() == problems.size(). RefineMany(problems, k) is this with
  // seed_keys[i] = (k, i).
  std::vector<RefineResult> RefineMany(const std::vector<RefineProblem>& problems,
                                       const std::vector<SeedKey>& seed_keys);

  RefineResult Refine(const RefineProblem& problem, uint64_t seed_key = 0);

  const RefineOptions& options() const { return options_; }

 private:
  RefineOptions options_;
};

// Refines one pose (for a robot or an AR app); see docs/refine_api.md.
// @param proposal  cam_from_model (mm) from another estimator
// @param k         intrinsics of the observed width x height image
// @param object    diameter and symmetric twin
// @param error     J for this observation (e.g. a CriticErrorFunction or an OracleErrorFunction)
RefineResult RefinePose(const Rigid3d& proposal,
                        const Intrinsics& k,
                        int width,
                        int height,
                        const ObjectModel& object,
                        ErrorFunction& error,
                        const RefineOptions& options);

}  // namespace ppc
