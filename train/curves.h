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

// One validation sample as scored at the end of an epoch (val_predictions.csv, val_scatter.png).
struct ValPrediction {
  std::string kind;         // proposal kind (ProposalKindName)
  double magnitude = 0;     // the proposal's magnitude (Proposal::magnitude)
  double true_px = 0;       // unsaturated eq. (1) error
  double target_px = 0;     // saturated training target
  double predicted_px = 0;  // the critic's estimate
};

// The scatter of predicted against true error (both axes 0 to the saturation and beyond, clipped at
// 60 px), coloured by proposal kind, with the 10 px near range marked; PNG, atomically.
void WriteValScatter(const std::vector<ValPrediction>& predictions, const std::string& title, const std::string& path);

}  // namespace ppc
