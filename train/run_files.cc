#include "train/run_files.h"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/util/errors.h"
#include "core/util/fs.h"

namespace ppc {
namespace {

constexpr char kStepHeader[] = "step,epoch,batch,lr,loss,l1_px,bce";
constexpr char kEpochHeader[] = "epoch,lr,train_loss,val_mae_px,val_spearman,val_spearman_near";

std::vector<std::string> DataLines(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header && !line.empty()) lines.push_back(line);
    header = false;
  }
  return lines;
}

}  // namespace

RunFiles::RunFiles(std::string out_dir) : out_(std::move(out_dir)) {}

void RunFiles::Reset() {
  step_rows_.clear();
  epochs_.clear();
  WriteFileAtomic(out_ + "/train_log.csv", std::string(kStepHeader) + "\n");
  WriteEpochs();
}

void RunFiles::TruncateTo(int epoch, int64_t step) {
  step_rows_.clear();
  for (const std::string& row : DataLines(out_ + "/train_log.csv"))
    if (std::stoll(row.substr(0, row.find(','))) <= step) step_rows_.push_back(row);
  epochs_.clear();
  for (const std::string& row : DataLines(out_ + "/epochs.csv")) {
    EpochRecord r;
    char comma;
    std::istringstream is(row);
    if (!(is >> r.epoch >> comma >> r.lr >> comma >> r.train_loss >> comma >> r.val_mae_px >> comma >> r.val_spearman >>
          comma >> r.val_spearman_near))
      throw IoError(out_ + "/epochs.csv: cannot parse row '" + row + "'; remove OUT to start afresh");
    if (r.epoch <= epoch) epochs_.push_back(r);
  }
  std::string text = std::string(kStepHeader) + "\n";
  for (const auto& row : step_rows_) text += row + "\n";
  WriteFileAtomic(out_ + "/train_log.csv", text);
  WriteEpochs();
}

void RunFiles::AppendStep(int64_t step, int epoch, int batch, double lr, double loss, double l1, double bce) {
  const std::string row = fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{:.6g}", step, epoch, batch, lr, loss, l1, bce);
  step_rows_.push_back(row);
  std::ofstream out(out_ + "/train_log.csv", std::ios::app);
  out << row << "\n";
  if (!out) throw IoError(out_ + "/train_log.csv: cannot append; is the disk full?");
}

void RunFiles::AppendEpoch(const EpochRecord& record) {
  epochs_.push_back(record);
  WriteEpochs();
}

void RunFiles::WriteEpochs() const {
  std::string text = std::string(kEpochHeader) + "\n";
  for (const EpochRecord& r : epochs_)
    text += fmt::format("{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", r.epoch, r.lr, r.train_loss, r.val_mae_px,
                        r.val_spearman, r.val_spearman_near);
  WriteFileAtomic(out_ + "/epochs.csv", text);
}

void RunFiles::WriteValPredictions(const std::vector<ValPrediction>& predictions) const {
  std::string text = "sample,kind,magnitude,true_px,target_px,predicted_px\n";
  for (size_t i = 0; i < predictions.size(); ++i) {
    const ValPrediction& p = predictions[i];
    text += fmt::format("{},{},{:.6g},{:.6g},{:.6g},{:.6g}\n", i, EnumName(p.kind), p.magnitude, p.true_px, p.target_px,
                        p.predicted_px);
  }
  WriteFileAtomic(out_ + "/val_predictions.csv", text);
}

void RunFiles::WriteSummary(bool completed,
                            double val_mae_px,
                            double val_spearman,
                            double val_spearman_near,
                            double samples_per_s,
                            double data_wait_share,
                            double seconds,
                            const std::string& device) const {
  nlohmann::json j;
  j["completed"] = completed;
  j["epochs"] = epochs_.empty() ? 0 : epochs_.back().epoch;
  j["val_mae_px"] = val_mae_px;
  j["val_spearman"] = val_spearman;
  j["val_spearman_near"] = val_spearman_near;
  j["samples_per_s"] = samples_per_s;
  j["data_wait_share"] = data_wait_share;
  j["seconds"] = seconds;
  j["device"] = device;
  WriteFileAtomic(out_ + "/summary.json", j.dump(2) + "\n");
}

}  // namespace ppc
