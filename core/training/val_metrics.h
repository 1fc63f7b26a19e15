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
  int group = -1;           // samples of one validation frame share it (data.val_group_size); -1 = none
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

// Ranking within one frame, where refinement compares poses (predictions with group >= 0):
// `spearman` is the mean over frames of rho(predicted, true) among the frame's proposals (frames
// whose true errors are not all equal); `pair_order_near` the share of the pairs of one frame with
// both true errors < near_px and apart by more than min_gap_px that the critic orders as the
// truth does (0.5: chance; a tie in the estimate counts half). Zero counts without groups.
struct FrameRanking {
  double spearman = 0;
  int frames = 0;
  double pair_order_near = 0;
  int pairs_near = 0;
};
FrameRanking ComputeFrameRanking(const std::vector<ValPrediction>& predictions,
                                 double near_px = 10.0,
                                 double min_gap_px = 1.0);

}  // namespace ppc
