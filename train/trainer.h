// ppc_train's library entry point: trains one critic per object (paper appendix A.2) on synthetic
// shards, optionally mixed with real BOP frames, and writes into OUT/:
//   resolved_config.yaml, train_log.csv (per step), epochs.csv (per epoch), checkpoints/last.pt
//   (every epoch, for --resume), critic.pt (final), training_curves.png, summary.json, and the latest
//   epoch's validation samples: val_predictions.csv (kind, magnitude, true, target, predicted) and
//   val_scatter.png (predicted against true error).
#pragma once

#include <map>
#include <string>

#include "core/training/train_options.h"
#include "core/training/val_metrics.h"

namespace ppc {

struct TrainSummary {
  int epochs_done = 0;
  int64_t steps_done = 0;
  bool completed = false;  // false when stopped by train.stop_after_epochs
  double val_mae_px = 0, val_spearman = 0, val_spearman_near = 0;
  double samples_per_s = 0;    // training samples per second of wall time (this process)
  double data_wait_share = 0;  // share of the training loop's time spent waiting for batches
  double seconds = 0;
  std::string device;
};

// Runs (or, with paths.resume, continues) a training run. Calls options.Check() first.
// IoError/ConfigError on bad inputs, std::runtime_error on a NaN loss.
TrainSummary RunTraining(const TrainOptions& options, const TrainPaths& paths);

// What ValidateCritic measured: the epoch figures plus the near range's Spearman by proposal kind.
struct Validation {
  std::string critic;  // the checkpoint file scored
  ValMetrics metrics;
  std::map<ProposalKind, KindNearRho> near_by_kind;
  FrameRanking frame;  // zero counts unless the validation comes in frames (data.val_group_size, a pool)
};

// Scores a trained critic on the validation samples `options` define (the shards' held-out tail,
// data.val_samples proposals of `options.proposals`, seed train.seed), built at the critic's own
// input and render sizes. `critic` as --init takes it: 'generic', a checkpoint (critic.pt, last.pt)
// or a run folder. Writes val_predictions.csv, val_scatter.png and validation.json (critic,
// val_mae_px, val_spearman, val_spearman_near, count, count_near, near_by_kind: {kind: {spearman,
// count}}) into paths.out. Lets runs trained with different proposal mixtures or initialisations be
// compared on one validation set.
Validation ValidateCritic(const TrainOptions& options, const TrainPaths& paths, const std::string& critic);

// One line: "ppc_train obj 1: 10 epochs, val MAE 3.1 px, Spearman 0.91 / 0.72 (<10 px), ...".
std::string SummaryLine(const TrainSummary& summary, const std::string& what);

}  // namespace ppc
