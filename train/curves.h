// The training-curves PNG: training loss and validation MAE (left) and validation Spearman over all
// samples and near ones (right) against the epoch, drawn with OpenCV (axes, ticks, labels, legend).
#pragma once

#include <string>
#include <vector>

namespace ppc {

struct EpochRecord {
  int epoch = 0;             // 1-based
  double lr = 0;
  double train_loss = 0;     // mean over the epoch's batches
  double val_mae_px = 0;
  double val_spearman = 0;
  double val_spearman_near = 0;
};

// Writes the plot to `path` (PNG, atomically). Precondition: at least one record.
void WriteTrainingCurves(const std::vector<EpochRecord>& records, const std::string& path);

}  // namespace ppc
