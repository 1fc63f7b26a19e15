// Validation scores of a critic: mean absolute error of the predicted error and the Spearman rank
// correlation between predicted and true error, over all samples and over those with a true error
// below a threshold (10 px: the range refinement works in).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/training/proposal_kind.h"

namespace ppc {

// Spearman's rho: the Pearson correlation of the ranks (ties get their mean rank). 0 when either
// side is constant. Precondition: equal sizes >= 2.
double SpearmanRho(const std::vector<double>& a, const std::vector<double>& b);

// One validation sample as scored at the end of an epoch (val_predictions.csv, val_scatter.png).
struct ValPrediction {
  ProposalKind kind = ProposalKind::kDepth;
  double magnitude = 0;     // the proposal's magnitude (Proposal::magnitude)
  double true_px = 0;       // unsaturated eq. (1) error
  double target_px = 0;     // saturated training target
  double predicted_px = 0;  // the critic's estimate
};

struct ValMetrics {
  double mae_px = 0;         // mean |predicted - target| (targets saturated as in training)
  double spearman = 0;       // rho(predicted, true) over all samples
  double spearman_near = 0;  // rho over samples with true error < near_px
  int count = 0, count_near = 0;
};

// @param predicted critic outputs, px
// @param target    saturated targets, px
// @param truth     unsaturated eq. (1) errors, px
// @param near_px   threshold of the "near" subset
ValMetrics ComputeValMetrics(const std::vector<double>& predicted,
                             const std::vector<double>& target,
                             const std::vector<double>& truth,
                             double near_px = 10.0);

// Spearman's rho within each proposal kind over the samples with true error < near_px (what the
// near range is made of: pure depth proposals rank worst, docs/training.md). A kind with fewer than
// two near samples has rho 0 and its count.
struct KindNearRho {
  double spearman = 0;
  int count = 0;
};
std::map<ProposalKind, KindNearRho> NearSpearmanByKind(const std::vector<ValPrediction>& predictions,
                                                       double near_px = 10.0);

}  // namespace ppc
