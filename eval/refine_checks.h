// Checks of refined poses that do not take the refining critic's word for it (issue 12 part 4). A
// critic fooled by images its training renderer did not make lowers its own estimate while it
// walks a good proposal away, so its estimate cannot tell when that happens. A refined pose is
// given the proposal back when
//   - edge_check (core/refine/edge_check.h): its silhouette contour lies farther from the frame's
//     edges than the proposal's, by more than edge_check.tolerance_px, or
//   - second_opinion: another critic (for example the generic one, trained on other objects and
//     other images) estimates it worse than the proposal by more than second_opinion.tolerance_px, or
//   - view_check: the refining critics themselves (the whole objective, an ensemble's mean too)
//     estimate it worse than the proposal by more than view_check.tolerance_px on the views of the
//     patch pair the objective did not average (HeldOutViews): refinement minimised the estimate on
//     its own views, noise included, so only views it never saw can say whether it went downhill in
//     the critic's judgement or only in its noise.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/intrinsics.h"
#include "core/geometry/rigid3.h"
#include "eval/eval_config.h"
#include "eval/eval_objects.h"

namespace ppc {

class RefineChecks {
 public:
  // `objects` (ppc_eval's, outliving this) gives meshes and diameters; `renderer` the run's renderer
  // (made on first use) and `mesh_of` an object's mesh id in it, both called only when a check runs.
  RefineChecks(const EvalConfig& config,
               const std::map<int, EvalObject>& objects,
               std::function<Renderer*()> renderer,
               std::function<int(int)> mesh_of);
  ~RefineChecks();

  bool enabled() const {
    return config_.edge_check.enabled || !config_.second_opinion.critics.empty() || config_.view_check.enabled;
  }

  // True when `refined` (the refinement of `proposal`, object obj_id, in frame `rgb` with
  // intrinsics k) passes every enabled check; false: give it the proposal back.
  bool Keep(const cv::Mat& rgb, const Intrinsics& k, int obj_id, const Rigid3d& proposal, const Rigid3d& refined);

  // What the checks did, for the refine summary: edge_checked / edge_reverted,
  // second_opinion_checked / second_opinion_reverted and the second critic's mean estimates,
  // view_check_checked / view_check_reverted and the held-out views' mean estimates.
  void Summarise(nlohmann::json* j) const;

 private:
  CriticBackend& SecondCritic(int obj_id);
  // The refining objective's estimates of `poses` on its held-out views; empty for an object
  // without a critic (the oracle's refinement: an info line, once).
  std::vector<double> HeldOutEstimates(const cv::Mat& rgb,
                                       const Intrinsics& k,
                                       int obj_id,
                                       const std::vector<Rigid3d>& poses);

  const EvalConfig& config_;
  const std::map<int, EvalObject>& objects_;
  std::function<Renderer*()> renderer_;
  std::function<int(int)> mesh_of_;
  // A check that compares a critic's estimates of the proposal and of the refined pose.
  struct EstimateTally {
    int checked = 0, reverted = 0;
    double proposal_sum = 0, refined_sum = 0;
    // Counts estimates e = {proposal, refined}; false (give the proposal back) when the refined
    // pose is estimated worse by more than tolerance_px.
    bool Keep(const std::vector<double>& e, double tolerance_px);
    // PREFIX_checked, PREFIX_reverted, PREFIX_mean_proposal_px, PREFIX_mean_refined_px.
    void Summarise(const std::string& prefix, nlohmann::json* j) const;
  };

  std::map<int, std::unique_ptr<CriticBackend>> second_;  // by object, loaded on first use
  int edge_checked_ = 0, edge_reverted_ = 0;
  EstimateTally second_tally_, view_tally_;
  bool view_check_skip_noted_ = false;
};

}  // namespace ppc
