// The training-curves PNG: training loss and validation MAE (left) and validation Spearman over all
// samples and near ones (right) against the epoch; and the validation scatter. Drawn with ppc's one
// plotting engine (core/plot/plot.h).
#pragma once

#include <string>
#include <vector>

#include "core/training/val_metrics.h"

namespace ppc {

struct EpochRecord {
  int epoch = 0;  // 1-based
  double lr = 0;
  double train_loss = 0;  // mean over the epoch's batches
  double val_mae_px = 0;
  double val_spearman = 0;
  double val_spearman_near = 0;
};

// Writes the plot to `path` (PNG, atomically). Precondition: at least one record.
void WriteTrainingCurves(const std::vector<EpochRecord>& records, const std::string& path);

// The scatter of predicted against true error (both axes 0 to the saturation and beyond, clipped at
// 60 px), coloured by proposal kind, with the 10 px near range marked; PNG, atomically.
void WriteValScatter(const std::vector<ValPrediction>& predictions, const std::string& title, const std::string& path);

}  // namespace ppc
