#include "core/refine/refiner.h"

#include <cmath>
#include <exception>
#include <limits>

#include "core/geometry/pose_params.h"
#include "core/refine/finite_difference.h"
#include "core/refine/optimizers.h"
#include "core/util/check.h"
#include "core/util/logging.h"
#include "core/util/progress.h"

namespace ppc {
namespace {

// One optimisation run: from the proposal or from its symmetric twin.
struct Run {
  int problem = 0;
  bool twin = false;
  bool failed = false;
  PoseParameterization param;
  Vector6d theta = Vector6d::Zero();
  AdamState rotation;
  MomentumSgdState lateral;
  AdamState depth;
  Rng rng;
  std::vector<double> errors;
  std::vector<Rigid3d> iterates;
  double final_error = std::numeric_limits<double>::infinity();
  double best_error = std::numeric_limits<double>::infinity();
  Rigid3d best_pose;

  Run(const RefineOptions& o, const RefineProblem& p, const Rigid3d& start, int index, bool is_twin, uint64_t seed)
      : problem(index),
        twin(is_twin),
        param(p.k, start, p.object.diameter_mm, o.zoom_scale, o.reference_patch_size),
        rotation(3, o.rotation.beta1, o.rotation.beta2, o.rotation.epsilon),
        lateral(2, o.lateral.momentum),
        depth(1, o.depth.beta1, o.depth.beta2, o.depth.epsilon),
        rng(seed),
        best_pose(start) {}

  Rigid3d Pose() const { return param.ToPose(PoseParams::FromVector(theta)); }
  // The error of the returned pose for options.result.
  double ResultError(bool best) const { return best ? best_error : final_error; }
};

bool AllFinite(const std::vector<double>& v) {
  for (const double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// EvaluateJointly for the non-failed runs; a run whose evaluation throws (retried alone) or
// returns non-finite values is marked failed. Returns the values per run (empty if failed).
std::vector<std::vector<double>> EvaluateRuns(std::vector<Run>& runs,
                                              const std::vector<RefineProblem>& problems,
                                              const std::vector<std::vector<Rigid3d>>& poses) {
  std::vector<ErrorFunction*> fns;
  std::vector<std::vector<Rigid3d>> ps;
  std::vector<size_t> index;
  for (size_t r = 0; r < runs.size(); ++r) {
    if (runs[r].failed) continue;
    fns.push_back(problems[runs[r].problem].error);
    ps.push_back(poses[r]);
    index.push_back(r);
  }
  std::vector<std::vector<double>> values(runs.size());
  std::vector<std::vector<double>> joint;
  try {
    joint = EvaluateJointly(fns, ps);
  } catch (const std::exception& e) {
    PPC_LOG_WARN("refine: joint evaluation failed ({}); evaluating runs one by one", e.what());
    joint.assign(fns.size(), {});
    for (size_t j = 0; j < fns.size(); ++j) {
      try {
        joint[j] = fns[j]->Evaluate(ps[j]);
      } catch (const std::exception& e2) {
        PPC_LOG_WARN("refine: error function failed for problem {}: {}", runs[index[j]].problem, e2.what());
      }
    }
  }
  for (size_t j = 0; j < index.size(); ++j) {
    Run& run = runs[index[j]];
    if (joint[j].size() != ps[j].size() || !AllFinite(joint[j])) {
      run.failed = true;
      continue;
    }
    values[index[j]] = std::move(joint[j]);
  }
  return values;
}

void UpdateRun(const RefineOptions& o, int it, const FdStencil& stencil, const std::vector<double>& values, Run* run) {
  const Rigid3d pose = run->Pose();
  run->errors.push_back(values[0]);
  run->iterates.push_back(pose);
  if (values[0] < run->best_error) {
    run->best_error = values[0];
    run->best_pose = pose;
  }
  const Vector6d g = GradientFromStencil(stencil, values);
  run->theta.head<3>() += run->rotation.Step(g.head<3>(), o.rotation.step * o.rotation.schedule.At(it));
  run->theta.segment<2>(3) += run->lateral.Step(g.segment<2>(3), o.lateral.step * o.lateral.schedule.At(it));
  run->theta.tail<1>() += run->depth.Step(g.tail<1>(), o.depth.step * o.depth.schedule.At(it));
}

// Runs all iterations, then evaluates each run's final iterate. Returns seconds in the error functions.
double Optimise(const RefineOptions& o, const std::vector<RefineProblem>& problems, std::vector<Run>* runs) {
  Vector6d steps;
  steps << Eigen::Vector3d::Constant(o.fd_step_rotation), Eigen::Vector2d::Constant(o.fd_step_lateral_px),
      o.fd_step_log_depth;
  const bool central = o.gradient == GradientScheme::kCentral;
  double error_time = 0.0;
  for (int it = 0; it < o.iterations; ++it) {
    const Vector6d it_steps = steps * o.fd_schedule.At(it);
    std::vector<FdStencil> stencils(runs->size());
    std::vector<std::vector<Rigid3d>> poses(runs->size());
    for (size_t r = 0; r < runs->size(); ++r) {
      Run& run = (*runs)[r];
      if (run.failed) continue;
      stencils[r] = MakeStencil(run.theta, it_steps, central, &run.rng);
      for (const Vector6d& p : stencils[r].points) poses[r].push_back(run.param.ToPose(PoseParams::FromVector(p)));
    }
    const double t0 = NowSeconds();
    const std::vector<std::vector<double>> values = EvaluateRuns(*runs, problems, poses);
    error_time += NowSeconds() - t0;
    for (size_t r = 0; r < runs->size(); ++r) {
      if (!(*runs)[r].failed) UpdateRun(o, it, stencils[r], values[r], &(*runs)[r]);
    }
  }
  std::vector<std::vector<Rigid3d>> finals(runs->size());
  for (size_t r = 0; r < runs->size(); ++r) finals[r] = {(*runs)[r].Pose()};
  const double t0 = NowSeconds();
  const std::vector<std::vector<double>> values = EvaluateRuns(*runs, problems, finals);
  error_time += NowSeconds() - t0;
  for (size_t r = 0; r < runs->size(); ++r) {
    Run& run = (*runs)[r];
    if (run.failed) continue;
    run.final_error = values[r][0];
    run.iterates.push_back(finals[r][0]);
    if (run.final_error < run.best_error) {
      run.best_error = run.final_error;
      run.best_pose = finals[r][0];
    }
  }
  return error_time;
}

// Corrects and checks every proposal; the result rows of unrefinable ones are final already.
std::vector<Rigid3d> PrepareStarts(const RefineOptions& o,
                                   const std::vector<RefineProblem>& problems,
                                   std::vector<RefineResult>* results) {
  std::vector<Rigid3d> starts(problems.size());
  for (size_t i = 0; i < problems.size(); ++i) {
    const RefineProblem& p = problems[i];
    RefineResult& res = (*results)[i];
    res.cam_from_model = p.proposal;
    Rigid3d start = p.proposal;
    if (o.correct_negative_depth && start.AllFinite() && start.translation.z() < 0.0) {
      start = CorrectNegativeDepth(start);
      res.stats.depth_corrected = true;
    }
    res.stats.status = p.error == nullptr
                           ? RefineStatus::kFailed
                           : CheckProposal(start, p.k, p.width, p.height, p.object.diameter_mm, o.zoom_scale);
    if (res.stats.status != RefineStatus::kOk) {
      PPC_LOG_WARN("refine: proposal {} not refined ({}); passed through unchanged", i,
                   RefineStatusName(res.stats.status));
    }
    starts[i] = start;
  }
  return starts;
}

}  // namespace

Refiner::Refiner(const RefineOptions& options) : options_(options) { options_.Check(); }

std::vector<RefineResult> Refiner::RefineMany(const std::vector<RefineProblem>& problems, uint64_t seed_key) {
  std::vector<SeedKey> seed_keys(problems.size());
  for (size_t i = 0; i < problems.size(); ++i) seed_keys[i] = {seed_key, i};
  return RefineMany(problems, seed_keys);
}

std::vector<RefineResult> Refiner::RefineMany(const std::vector<RefineProblem>& problems,
                                              const std::vector<SeedKey>& seed_keys) {
  PPC_CHECK_EQ(seed_keys.size(), problems.size());
  const double t_start = NowSeconds();
  const RefineOptions& o = options_;
  std::vector<RefineResult> results(problems.size());
  const std::vector<Rigid3d> starts = PrepareStarts(o, problems, &results);
  std::vector<Run> runs;
  for (size_t i = 0; i < problems.size(); ++i) {
    if (results[i].stats.status != RefineStatus::kOk) continue;
    const int idx = static_cast<int>(i);
    runs.emplace_back(o, problems[i], starts[i], idx, false,
                      DeriveSeed(o.seed, seed_keys[i].first, seed_keys[i].second, 0));
    const std::optional<Rigid3d>& twin = problems[i].object.symmetric_twin;
    if (o.symmetric_twin && twin) {
      runs.emplace_back(o, problems[i], starts[i] * *twin, idx, true,
                        DeriveSeed(o.seed, seed_keys[i].first, seed_keys[i].second, 1));
    }
  }
  const double error_time = Optimise(o, problems, &runs);
  const bool best = o.result == ResultIterate::kBest;
  std::vector<const Run*> kept(problems.size(), nullptr);
  std::vector<int> evaluations(problems.size(), 0);
  const int per_iteration = EvaluationsPerIteration(o.gradient);
  for (const Run& run : runs) {
    evaluations[run.problem] += static_cast<int>(run.errors.size()) * per_iteration + 1;
    if (run.failed) continue;
    const Run*& k = kept[run.problem];
    if (k == nullptr || run.ResultError(best) < k->ResultError(best)) k = &run;
  }
  const double elapsed = NowSeconds() - t_start;
  for (size_t i = 0; i < problems.size(); ++i) {
    RefineStats& s = results[i].stats;
    s.time_s = elapsed;
    s.error_time_s = error_time;
    s.evaluations = evaluations[i];
    if (s.status != RefineStatus::kOk) continue;
    const Run* run = kept[i];
    if (run == nullptr) {
      s.status = RefineStatus::kFailed;
      PPC_LOG_WARN("refine: proposal {} failed in the error function; passed through unchanged", i);
      continue;
    }
    results[i].cam_from_model = best ? run->best_pose : run->iterates.back();
    s.used_twin = run->twin;
    s.iterations = static_cast<int>(run->errors.size());
    s.initial_error = run->errors.empty() ? run->final_error : run->errors.front();
    s.final_error = run->ResultError(best);
    s.errors = run->errors;
    s.iterates = run->iterates;
  }
  return results;
}

RefineResult Refiner::Refine(const RefineProblem& problem, uint64_t seed_key) {
  return RefineMany({problem}, seed_key).front();
}

RefineResult RefinePose(const Rigid3d& proposal,
                        const Intrinsics& k,
                        int width,
                        int height,
                        const ObjectModel& object,
                        ErrorFunction& error,
                        const RefineOptions& options) {
  RefineProblem p;
  p.proposal = proposal;
  p.k = k;
  p.width = width;
  p.height = height;
  p.object = object;
  p.error = &error;
  return Refiner(options).Refine(p);
}

}  // namespace ppc
