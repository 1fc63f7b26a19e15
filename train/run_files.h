// The files a training run keeps in OUT/: train_log.csv (one row per optimiser step), epochs.csv
// (one row per epoch, reloaded on --resume), val_predictions.csv (the latest epoch's validation
// samples), checkpoints/last.pt, summary.json and, with online frames, online_datagen_config.yaml.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "train/curves.h"

namespace ppc {

class RunFiles {
 public:
  explicit RunFiles(std::string out_dir);

  std::string LastCheckpoint() const { return out_ + "/checkpoints/last.pt"; }
  // The online frames' randomisation as the run resolved it (every key of a datagen YAML), kept so
  // that --resume can tell when the datagen YAML behind data.online_datagen_config was edited.
  std::string OnlineDatagenRecord() const { return out_ + "/online_datagen_config.yaml"; }
  // A fresh run: empty logs with headers.
  void Reset();
  // On resume: keep the rows up to `epoch` / `step` (later ones belong to the interrupted part).
  void TruncateTo(int epoch, int64_t step);

  void AppendStep(int64_t step, int epoch, int batch, double lr, double loss, double l1, double bce);
  void AppendEpoch(const EpochRecord& record);
  const std::vector<EpochRecord>& epochs() const { return epochs_; }
  // val_predictions.csv: the latest epoch's validation samples (replaced each epoch).
  void WriteValPredictions(const std::vector<ValPrediction>& predictions) const;

  void WriteSummary(bool completed,
                    double val_mae_px,
                    double val_spearman,
                    double val_spearman_near,
                    double samples_per_s,
                    double data_wait_share,
                    double seconds,
                    const std::string& device) const;

 private:
  void WriteEpochs() const;
  std::string out_;
  std::vector<std::string> step_rows_;
  std::vector<EpochRecord> epochs_;
};

}  // namespace ppc
