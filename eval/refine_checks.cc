#include "eval/refine_checks.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/refine/edge_check.h"
#include "core/util/check.h"
#include "core/util/logging.h"

namespace ppc {

RefineChecks::RefineChecks(const EvalConfig& config,
                           const std::map<int, EvalObject>& objects,
                           std::function<Renderer*()> renderer,
                           std::function<int(int)> mesh_of)
    : config_(config), objects_(objects), renderer_(std::move(renderer)), mesh_of_(std::move(mesh_of)) {}

RefineChecks::~RefineChecks() = default;

CriticBackend& RefineChecks::SecondCritic(int obj_id) {
  std::unique_ptr<CriticBackend>& c = second_[obj_id];
  if (!c) {
    const EvalObject& o = objects_.at(obj_id);
    const std::string path = CriticCheckpointFor(config_.second_opinion.critics, "", obj_id);
    PPC_LOG_INFO("object {}: second opinion from {}", obj_id, path);
    c = std::make_unique<CriticBackend>(path, renderer_(), o.mesh, o.model.diameter_mm, config_.critic);
  }
  return *c;
}

namespace {

// Puts critic backends on the views their objective did not average (HeldOutViews) for its
// lifetime, then gives them their own views back (also when the evaluation throws).
class ViewsOverride {
 public:
  ViewsOverride(const std::vector<CriticBackend*>& backends, int obj_id) : backends_(backends) {
    std::vector<std::vector<int>> held_out;
    for (CriticBackend* b : backends_) {
      held_out.push_back(HeldOutViews(b->test_views()));
      PPC_CHECK_MSG(!held_out.back().empty(), "view_check: object " << obj_id << "'s critic averages all 8 views");
    }
    for (size_t i = 0; i < backends_.size(); ++i) {
      saved_.push_back(backends_[i]->views());
      backends_[i]->set_views(held_out[i]);
    }
  }
  ~ViewsOverride() {
    for (size_t i = 0; i < backends_.size(); ++i) backends_[i]->set_views(saved_[i]);
  }
  ViewsOverride(const ViewsOverride&) = delete;
  ViewsOverride& operator=(const ViewsOverride&) = delete;

 private:
  std::vector<CriticBackend*> backends_;
  std::vector<std::vector<int>> saved_;
};

}  // namespace

std::vector<double> RefineChecks::HeldOutEstimates(const cv::Mat& rgb,
                                                   const Intrinsics& k,
                                                   int obj_id,
                                                   const std::vector<Rigid3d>& poses) {
  const EvalObject& o = objects_.at(obj_id);
  if (!o.critic) {
    if (!view_check_skip_noted_) {
      PPC_LOG_INFO("view_check: object {} is refined without a critic (the oracle): nothing to check", obj_id);
      view_check_skip_noted_ = true;
    }
    return {};
  }
  // Every backend of the objective on its held-out views for this one evaluation, then back.
  std::vector<CriticBackend*> backends{o.critic.get()};
  for (const auto& e : o.ensemble) backends.push_back(e.get());
  const ViewsOverride held_out(backends, obj_id);
  // poses.front() is the proposal: the objective's own colour mapping (critic.colour_match)
  return MakeCriticError(o, rgb, k, &poses.front())->Evaluate(poses);
}

bool RefineChecks::EstimateTally::Keep(const std::vector<double>& e, double tolerance_px) {
  ++checked;
  proposal_sum += e[0];
  refined_sum += e[1];
  if (e[1] <= e[0] + tolerance_px) return true;
  ++reverted;
  return false;
}

void RefineChecks::EstimateTally::Summarise(const std::string& prefix, nlohmann::json* j) const {
  (*j)[prefix + "_checked"] = checked;
  (*j)[prefix + "_reverted"] = reverted;
  const double n = std::max(1, checked);
  (*j)[prefix + "_mean_proposal_px"] = proposal_sum / n;
  (*j)[prefix + "_mean_refined_px"] = refined_sum / n;
}

bool RefineChecks::Keep(
    const cv::Mat& rgb, const Intrinsics& k, int obj_id, const Rigid3d& proposal, const Rigid3d& refined) {
  if (config_.edge_check.enabled) {
    const EvalObject& o = objects_.at(obj_id);
    const std::vector<double> d = ContourEdgeDistances(*renderer_(), mesh_of_(obj_id), rgb, k, o.model.diameter_mm,
                                                       proposal, {proposal, refined}, config_.edge_check);
    ++edge_checked_;
    if (d[1] > d[0] + config_.edge_check.tolerance_px) {  // the critic walked away from the image's edges
      ++edge_reverted_;
      return false;
    }
  }
  if (!config_.second_opinion.critics.empty()) {  // the other critic disagrees
    const std::vector<double> e = CriticErrorFunction(&SecondCritic(obj_id), rgb, k).Evaluate({proposal, refined});
    if (!second_tally_.Keep(e, config_.second_opinion.tolerance_px)) return false;
  }
  if (config_.view_check.enabled) {  // downhill only on the views it optimised
    const std::vector<double> e = HeldOutEstimates(rgb, k, obj_id, {proposal, refined});
    if (!e.empty() && !view_tally_.Keep(e, config_.view_check.tolerance_px)) return false;
  }
  return true;
}

void RefineChecks::Summarise(nlohmann::json* j) const {
  if (config_.edge_check.enabled) {
    (*j)["edge_checked"] = edge_checked_;
    (*j)["edge_reverted"] = edge_reverted_;
  }
  if (!config_.second_opinion.critics.empty()) second_tally_.Summarise("second_opinion", j);
  if (config_.view_check.enabled) view_tally_.Summarise("view_check", j);
}

}  // namespace ppc
