#include "train/trainer.h"

#include "train/resume_check.h"

#include <torch/torch.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/io/mesh.h"
#include "core/model/checkpoint.h"
#include "core/model/critic.h"
#include "core/model/weights.h"
#include "core/util/config.h"
#include "core/util/fs.h"
#include "core/util/logging.h"
#include "core/util/progress.h"
#include "train/batch_loader.h"
#include "train/curves.h"
#include "train/run_files.h"
#include "train/training_data.h"
#include "train/val_metrics.h"

namespace ppc {
namespace {

struct Batch {
  torch::Tensor obs, rend, seg, target, mismatch;  // mismatch: undefined without model.mismatch_head
  std::vector<double> target_px, true_px;
  std::vector<Proposal> proposals;
};

torch::Tensor ImagesToTensor(const std::vector<TrainingSample>& samples, bool rendered) {
  const int s = (rendered ? samples[0].rend : samples[0].obs).rows;
  torch::Tensor t = torch::empty({static_cast<long>(samples.size()), s, s, 3}, torch::kUInt8);
  for (size_t i = 0; i < samples.size(); ++i) {
    const cv::Mat& m = rendered ? samples[i].rend : samples[i].obs;
    std::memcpy(t[static_cast<long>(i)].data_ptr(), m.data, static_cast<size_t>(s) * s * 3);
  }
  return t.permute({0, 3, 1, 2}).to(torch::kFloat32).div_(255.0);
}

// N x 1 x G x G float tensor of the samples' CV_32FC1 G x G maps `field` (seg or mismatch).
torch::Tensor MapsToTensor(const std::vector<TrainingSample>& samples, cv::Mat TrainingSample::*field) {
  const int g = (samples[0].*field).rows;
  torch::Tensor t = torch::empty({static_cast<long>(samples.size()), 1, g, g}, torch::kFloat32);
  for (size_t i = 0; i < samples.size(); ++i) {
    const cv::Mat& src = samples[i].*field;
    PPC_CHECK(src.rows == g && src.cols == g && src.type() == CV_32FC1);
    const cv::Mat m = src.isContinuous() ? src : src.clone();
    std::memcpy(t[static_cast<long>(i)].data_ptr(), m.data, static_cast<size_t>(g) * g * sizeof(float));
  }
  return t;
}

Batch ToBatch(const std::vector<TrainingSample>& samples, const torch::Device& device) {
  Batch b;
  b.target = torch::empty({static_cast<long>(samples.size())}, torch::kFloat32);
  for (size_t i = 0; i < samples.size(); ++i) {
    b.target[static_cast<long>(i)] = samples[i].target_px;
    b.target_px.push_back(samples[i].target_px);
    b.true_px.push_back(samples[i].true_px);
    b.proposals.push_back(samples[i].proposal);
  }
  b.obs = ImagesToTensor(samples, false).to(device);
  b.rend = ImagesToTensor(samples, true).to(device);
  b.seg = MapsToTensor(samples, &TrainingSample::seg).to(device);
  if (!samples[0].mismatch.empty()) b.mismatch = MapsToTensor(samples, &TrainingSample::mismatch).to(device);
  b.target = b.target.to(device);
  return b;
}

// The paper's L1 between predicted and target error, or with offset > 0 the L1 between their
// log(e + offset) (train.reproj_log_offset_px).
torch::Tensor ReprojectionLoss(const torch::Tensor& predicted, const torch::Tensor& target, double offset) {
  if (offset <= 0) return torch::l1_loss(predicted, target);
  return torch::l1_loss(torch::log(predicted + offset), torch::log(target + offset));
}

torch::Device PickDevice(const std::string& wanted) {
  if (wanted == "cuda" && !torch::cuda::is_available())
    throw ConfigError("train.device = cuda but no CUDA device is available (libtorch CPU build?)");
  if (wanted == "cpu" || !torch::cuda::is_available()) return torch::kCPU;
  return torch::kCUDA;
}

// averaged = decay * averaged + (1 - decay) * critic, over parameters and floating-point buffers
// (BatchNorm running statistics); other buffers (batch counters) are copied.
void UpdateAverage(Critic& averaged, Critic& critic, double decay) {
  torch::NoGradGuard no_grad;
  auto a = averaged->parameters(), p = critic->parameters();
  for (size_t i = 0; i < a.size(); ++i) a[i].mul_(decay).add_(p[i], 1.0 - decay);
  auto ab = averaged->buffers(), pb = critic->buffers();
  for (size_t i = 0; i < ab.size(); ++i) {
    if (ab[i].is_floating_point()) {
      ab[i].mul_(decay).add_(pb[i], 1.0 - decay);
    } else {
      ab[i].copy_(pb[i]);
    }
  }
}

// Scores the validation set; `predictions` receives one row per sample (for val_predictions.csv).
ValMetrics Evaluate(Critic& critic, const std::vector<Batch>& val, std::vector<ValPrediction>* predictions) {
  torch::NoGradGuard no_grad;
  critic->eval();
  predictions->clear();
  for (const Batch& b : val) {
    const torch::Tensor e = critic->EstimateError(b.obs, b.rend).to(torch::kCPU).to(torch::kDouble).contiguous();
    for (size_t i = 0; i < b.proposals.size(); ++i) {
      const Proposal& p = b.proposals[i];
      predictions->push_back({ProposalKindName(p.kind), p.magnitude, b.true_px[i], b.target_px[i],
                              e[static_cast<long>(i)].item<double>()});
    }
  }
  critic->train();
  std::vector<double> pred, target, truth;
  for (const ValPrediction& p : *predictions) {
    pred.push_back(p.predicted_px);
    target.push_back(p.target_px);
    truth.push_back(p.true_px);
  }
  return ComputeValMetrics(pred, target, truth);
}

// val_predictions.csv and val_scatter.png (titled `label`: figures appended) of one scoring.
void WriteValidationFiles(const std::string& out, const std::vector<ValPrediction>& predictions,
                          const ValMetrics& m, const std::string& label) {
  RunFiles(out).WriteValPredictions(predictions);
  WriteValScatter(predictions, fmt::format("{}: Spearman {:.3f}, near (< 10 px) {:.3f} over {} samples", label,
                                           m.spearman, m.spearman_near, m.count_near),
                  out + "/val_scatter.png");
}

}  // namespace

TrainSummary RunTraining(const TrainOptions& options, const TrainPaths& paths) {
  options.Check();
  const ScheduleOptions& sch = options.train;
  if (sch.intra_op_threads > 0) torch::set_num_threads(sch.intra_op_threads);
  const torch::Device device = PickDevice(sch.device);
  TrainingData data(options, paths);
  EnsureDirectory(paths.out);
  const std::string config_yaml = YAML::Dump(OptionsToYaml(options));
  const bool resume = paths.resume && CheckResume(RunFiles(paths.out).LastCheckpoint(), config_yaml,
                                                  paths.resume_changed_config);  // before anything is written
  WriteFileAtomic(paths.out + "/resolved_config.yaml", config_yaml + "\n");

  torch::manual_seed(DeriveSeed(sch.seed, 1));
  Critic critic(options.model);
  if (!sch.pretrained.empty()) {
    const WeightImportStats st = ImportFlowNet2SWeights(sch.pretrained, critic);
    PPC_LOG_INFO("loaded {} FlowNet2-S tensors from {} ({} unused)", st.loaded, sch.pretrained, st.ignored.size());
  }
  critic->to(device);
  // The moving average of the weights (train.weight_average > 0), starting at the initial weights.
  Critic averaged{nullptr};
  if (sch.weight_average > 0) {
    averaged = Critic(options.model);
    averaged->to(device);
    UpdateAverage(averaged, critic, 0.0);  // = a copy
  }
  Critic* averaged_ptr = sch.weight_average > 0 ? &averaged : nullptr;
  torch::optim::Adam adam(critic->parameters(), torch::optim::AdamOptions(sch.lr).weight_decay(sch.weight_decay));
  RunFiles files(paths.out);
  int start_epoch = 0;
  int64_t step = 0;
  if (resume) {
    const CheckpointState st = LoadCheckpoint(files.LastCheckpoint(), critic, &adam, averaged_ptr);
    start_epoch = static_cast<int>(st.epoch);
    step = st.step;
    files.TruncateTo(start_epoch, step);
    PPC_LOG_INFO("resuming {} after epoch {} (step {})", files.LastCheckpoint(), start_epoch, step);
  } else {
    files.Reset();
  }

  std::vector<Batch> val;
  for (const auto& samples : data.ValidationBatches(sch.batch_size)) val.push_back(ToBatch(samples, device));

  const int end_epoch = sch.stop_after_epochs > 0 ? std::min(sch.epochs, sch.stop_after_epochs) : sch.epochs;
  const int64_t first_seq = static_cast<int64_t>(start_epoch) * sch.batches_per_epoch;
  const int64_t count = static_cast<int64_t>(end_epoch) * sch.batches_per_epoch - first_seq;
  BatchLoader loader(std::max<int64_t>(count, 0), options.data.workers, options.data.prefetch_batches,
                     [&data] { return data.MakeWorker(); },
                     [&data, &sch, first_seq](SampleWorker& w, int64_t seq) {
                       const int64_t global = first_seq + seq;
                       return data.TrainBatch(w, global / sch.batches_per_epoch, global % sch.batches_per_epoch);
                     });
  Progress progress("train batches", count);
  const double t0 = NowSeconds();
  TrainSummary summary;
  summary.device = device.str();
  for (int epoch = start_epoch; epoch < end_epoch; ++epoch) {
    const double lr = sch.lr * std::pow(sch.lr_gamma, epoch / sch.lr_step_epochs);
    for (auto& group : adam.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    double loss_sum = 0;
    for (int b = 0; b < sch.batches_per_epoch; ++b) {
      const Batch batch = ToBatch(loader.Next(), device);
      torch::manual_seed(DeriveSeed(sch.seed, 2, static_cast<uint64_t>(epoch), static_cast<uint64_t>(b)));
      const CriticOutput out = critic->forward(batch.obs, batch.rend);
      const torch::Tensor l1 = ReprojectionLoss(out.error_px, batch.target, sch.reproj_log_offset_px);
      const torch::Tensor bce = torch::binary_cross_entropy_with_logits(out.seg_logits, batch.seg);
      torch::Tensor loss = sch.reproj_weight * l1 + sch.seg_weight * bce;
      if (sch.mismatch_weight > 0)
        loss = loss + sch.mismatch_weight * torch::binary_cross_entropy_with_logits(out.mismatch_logits, batch.mismatch);
      const double loss_v = loss.item<double>();
      if (!std::isfinite(loss_v))
        throw std::runtime_error(fmt::format("non-finite loss at epoch {} batch {}; lower train.lr", epoch + 1, b));
      adam.zero_grad();
      loss.backward();
      adam.step();
      ++step;
      if (averaged_ptr) {
        UpdateAverage(averaged, critic, std::min(sch.weight_average, (1.0 + step) / (10.0 + step)));
      }
      loss_sum += loss_v;
      files.AppendStep(step, epoch + 1, b, lr, loss_v, l1.item<double>(), bce.item<double>());
      progress.Add();
    }
    std::vector<ValPrediction> predictions;
    const ValMetrics m = Evaluate(averaged_ptr ? averaged : critic, val, &predictions);
    WriteValidationFiles(paths.out, predictions, m, fmt::format("epoch {}", epoch + 1));
    files.AppendEpoch({epoch + 1, lr, loss_sum / sch.batches_per_epoch, m.mae_px, m.spearman, m.spearman_near});
    SaveCheckpoint(files.LastCheckpoint(), critic, &adam, {epoch + 1, step, "", config_yaml}, averaged_ptr);
    WriteTrainingCurves(files.epochs(), paths.out + "/training_curves.png");
    PPC_LOG_INFO("epoch {}/{}: loss {:.4f}, val MAE {:.2f} px, Spearman {:.3f}, near {:.3f} ({} samples < 10 px)",
                 epoch + 1, sch.epochs, loss_sum / sch.batches_per_epoch, m.mae_px, m.spearman, m.spearman_near,
                 m.count_near);
    summary.epochs_done = epoch + 1;
  }
  progress.Finish();
  summary.seconds = NowSeconds() - t0;
  summary.steps_done = step;
  summary.completed = summary.epochs_done == sch.epochs || start_epoch == sch.epochs;
  if (!files.epochs().empty()) {
    const EpochRecord& last = files.epochs().back();
    summary.val_mae_px = last.val_mae_px;
    summary.val_spearman = last.val_spearman;
    summary.val_spearman_near = last.val_spearman_near;
  }
  summary.samples_per_s = summary.seconds > 0 ? count * sch.batch_size / summary.seconds : 0;
  summary.data_wait_share = summary.seconds > 0 ? loader.wait_seconds() / summary.seconds : 0;
  if (summary.completed) {
    // critic.pt: the weights validation scored (the moving average when there is one).
    SaveCheckpoint(paths.out + "/critic.pt", averaged_ptr ? averaged : critic, nullptr, {sch.epochs, step, "", config_yaml});
  }
  files.WriteSummary(summary.completed, summary.val_mae_px, summary.val_spearman, summary.val_spearman_near,
                     summary.samples_per_s, summary.data_wait_share, summary.seconds, summary.device);
  return summary;
}

ValMetrics ValidateCritic(const TrainOptions& options, const TrainPaths& paths, const std::string& critic_path) {
  TrainOptions o = options;
  Critic critic = LoadCriticForInference(critic_path, &o.model);  // samples at the critic's own sizes
  o.data.online_share = 0;      // validation never observes online frames
  o.model.mismatch_head = false;  // nor needs the mismatch targets (the critic keeps its head)
  o.train.mismatch_weight = 0;
  o.Check();
  if (o.train.intra_op_threads > 0) torch::set_num_threads(o.train.intra_op_threads);
  const TrainingData data(o, paths);
  std::vector<Batch> val;
  for (const auto& samples : data.ValidationBatches(o.train.batch_size)) val.push_back(ToBatch(samples, torch::kCPU));
  std::vector<ValPrediction> predictions;
  const ValMetrics m = Evaluate(critic, val, &predictions);
  EnsureDirectory(paths.out);
  WriteValidationFiles(paths.out, predictions, m, std::filesystem::path(critic_path).filename().string());
  nlohmann::json j;
  j["critic"] = critic_path;
  j["val_mae_px"] = m.mae_px;
  j["val_spearman"] = m.spearman;
  j["val_spearman_near"] = m.spearman_near;
  j["count"] = m.count;
  j["count_near"] = m.count_near;
  WriteFileAtomic(paths.out + "/validation.json", j.dump(2) + "\n");
  return m;
}

std::string SummaryLine(const TrainSummary& s, int obj_id) {
  return fmt::format(
      "ppc_train obj {}: {} epochs ({}), val MAE {:.2f} px, Spearman {:.3f}, near (<10 px) {:.3f}, "
      "{:.1f} samples/s, data wait {:.0f} %, {:.0f} s on {}",
      obj_id, s.epochs_done, s.completed ? "complete" : "stopped", s.val_mae_px, s.val_spearman,
      s.val_spearman_near, s.samples_per_s, 100 * s.data_wait_share, s.seconds, s.device);
}

}  // namespace ppc
