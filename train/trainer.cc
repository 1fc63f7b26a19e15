#include "train/trainer.h"

#include "train/resume_check.h"

#include <torch/torch.h>

#include <fmt/format.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/io/mesh.h"
#include "core/model/checkpoint.h"
#include "core/model/critic.h"
#include "core/model/critic_files.h"
#include "core/model/device.h"
#include "core/training/batch_loader.h"
#include "core/training/train_loop.h"
#include "core/training/training_data.h"
#include "core/training/val_metrics.h"
#include "core/util/config.h"
#include "core/util/fs.h"
#include "core/util/logging.h"
#include "core/util/progress.h"
#include "train/curves.h"
#include "train/distributed.h"
#include "train/run_files.h"
#include "train/stop_signal.h"

namespace ppc {
namespace {

// val_predictions.csv and val_scatter.png (titled `label`: figures appended) of one scoring.
void WriteValidationFiles(const std::string& out,
                          const std::vector<ValPrediction>& predictions,
                          const ValMetrics& m,
                          const std::string& label) {
  RunFiles(out).WriteValPredictions(predictions);
  WriteValScatter(predictions,
                  fmt::format("{}: Spearman {:.3f}, near (< 10 px) {:.3f} over {} samples", label, m.spearman,
                              m.spearman_near, m.count_near),
                  out + "/val_scatter.png");
}

// Restores model and schedule position from OUT/checkpoints/last.pt (--resume) or starts the logs
// afresh; returns the epochs already done.
// `resume`: CheckResume said the run continues from files.LastCheckpoint().
// `root`: this process writes the run's files (rank 0); the other ranks only read the checkpoint.
int StartOrResume(TrainModel& model, RunFiles& files, const TrainOptions& options, bool resume, bool root) {
  if (!resume) {
    if (root) files.Reset();
    return 0;
  }
  const CheckpointState st =
      LoadCheckpoint(files.LastCheckpoint(), model.critic, model.adam.get(), model.averaged_or_null());
  if (!root) {
    model.step = st.step;
    return static_cast<int>(st.epoch);
  }
  if (st.patch.RenderedAs(options.Patches()) != options.Patches()) {
    throw ConfigError(files.LastCheckpoint() + ": --resume with another patch geometry than the checkpoint's (" +
                      YAML::Dump(OptionsToYaml(st.patch)) + "); keep model and sample options as they were");
  }
  if (st.patch != options.Patches()) {  // CheckResume let it through: --resume-changed-config
    PPC_LOG_INFO("resuming with the proposal rendered at {} px x {} (the checkpoint was trained at {} px x {})",
                 options.Patches().render_size, options.Patches().render_supersample, st.patch.render_size,
                 st.patch.render_supersample);
  }
  model.step = st.step;
  const int start_epoch = static_cast<int>(st.epoch);
  files.TruncateTo(start_epoch, model.step);
  PPC_LOG_INFO("resuming {} after epoch {} (step {})", files.LastCheckpoint(), start_epoch, model.step);
  return start_epoch;
}

void FillSummary(TrainSummary* summary,
                 const RunFiles& files,
                 const ScheduleOptions& sch,
                 int start_epoch,
                 int64_t batches,
                 double seconds,
                 double wait_seconds) {
  summary->seconds = seconds;
  summary->completed = summary->epochs_done == sch.epochs || start_epoch == sch.epochs;
  if (!files.epochs().empty()) {
    const EpochRecord& last = files.epochs().back();
    summary->val_mae_px = last.val_mae_px;
    summary->val_spearman = last.val_spearman;
    summary->val_spearman_near = last.val_spearman_near;
  }
  summary->samples_per_s = seconds > 0 ? batches * sch.batch_size / seconds : 0;
  summary->data_wait_share = seconds > 0 ? wait_seconds / seconds : 0;
}

// Data parallelism (train/distributed.h): every rank builds its share of each global batch, the
// gradients, BatchNorm statistics and logged losses are averaged over the ranks, rank 0 scores,
// logs and writes; the stop decision is rank 0's.
void JoinProcessGroup(ProcessGroup& group, TrainModel& model) {
  if (group.world_size() == 1) return;
  model.rank = group.rank();
  model.average_gradients = [&group](const std::vector<torch::Tensor>& p) { group.AverageGradients(p); };
  model.average_tensors = [&group](const std::vector<torch::Tensor>& t) { group.AverageTensors(t); };
  model.average_value = [&group](double v) { return group.Average(v); };
  std::vector<torch::Tensor> state = model.critic->parameters();  // rank 0's start (the same by seed)
  for (const torch::Tensor& b : model.critic->buffers()) state.push_back(b);
  if (model.averaged) {
    for (const torch::Tensor& p : model.averaged->parameters()) state.push_back(p);
    for (const torch::Tensor& b : model.averaged->buffers()) state.push_back(b);
  }
  group.Broadcast(state);
  PPC_LOG_INFO("rank {} of {}: data-parallel training, gradients averaged over the ranks", group.rank(),
               group.world_size());
}

}  // namespace

TrainSummary RunTraining(const TrainOptions& options, const TrainPaths& paths) {
  options.Check();
  const ScheduleOptions& sch = options.train;
  const DistributedEnv env = DistributedEnvFromEnvironment();
  const auto [share_begin, share_end] = BatchShare(sch.batch_size, env.rank, env.world_size);
  const bool root = env.rank == 0;
  if (sch.intra_op_threads > 0) torch::set_num_threads(sch.intra_op_threads);
  const torch::Device device = PickDevice(sch.device, "train.device");
  TrainingData data(options, paths);
  EnsureDirectory(paths.out);
  const std::string config_yaml = YAML::Dump(OptionsToYaml(options));
  RunFiles files(paths.out);
  const bool resume = paths.resume && CheckResume(files.LastCheckpoint(), config_yaml,
                                                  paths.resume_changed_config,  // before anything is written
                                                  YAML::Dump(OptionsToYaml(TrainOptions())));
  const std::string online_yaml = data.OnlineDatagenYaml();
  if (resume && !online_yaml.empty())
    CheckResumeOnlineFrames(files.OnlineDatagenRecord(), online_yaml, paths.resume_changed_config);
  ProcessGroup group(env);  // rendezvous with the other ranks (none in a single process)
  if (root) {
    WriteFileAtomic(paths.out + "/resolved_config.yaml", config_yaml + "\n");
    if (!online_yaml.empty()) WriteFileAtomic(files.OnlineDatagenRecord(), online_yaml);
  }
  TrainModel model(options, device);
  const int start_epoch = StartOrResume(model, files, options, resume, root);
  JoinProcessGroup(group, model);

  std::vector<Batch> val;  // scored by rank 0
  if (root)
    for (const auto& samples : data.ValidationBatches(sch.batch_size)) val.push_back(ToBatch(samples, device));
  const int end_epoch = sch.stop_after_epochs > 0 ? std::min(sch.epochs, sch.stop_after_epochs) : sch.epochs;
  const int64_t first_seq = static_cast<int64_t>(start_epoch) * sch.batches_per_epoch;
  const int64_t count = std::max<int64_t>(static_cast<int64_t>(end_epoch) * sch.batches_per_epoch - first_seq, 0);
  const int begin = env.IsDistributed() ? share_begin : 0, end = env.IsDistributed() ? share_end : -1;
  BatchLoader loader(
      count, options.data.workers, options.data.prefetch_batches, [&data] { return data.MakeWorker(); },
      [&data, &sch, first_seq, begin, end](SampleWorker& w, int64_t seq) {
        const int64_t global = first_seq + seq;
        return data.TrainBatch(w, global / sch.batches_per_epoch, global % sch.batches_per_epoch, begin, end);
      });
  Progress progress("train batches", count);
  const double t0 = NowSeconds();
  TrainSummary summary;
  summary.device = device.str();
  for (int epoch = start_epoch; epoch < end_epoch; ++epoch) {
    const double loss = TrainEpoch(model, loader, sch, epoch, [&](int b, double lr, const StepLosses& l) {
      if (root) files.AppendStep(model.step, epoch + 1, b, lr, l.loss, l.l1, l.bce);
      progress.Add();
    });
    summary.epochs_done = epoch + 1;
    const bool out_of_time = paths.stop_after_minutes > 0 && NowSeconds() - t0 >= 60.0 * paths.stop_after_minutes;
    bool stop = epoch + 1 < end_epoch && (out_of_time || StopRequested());
    if (root) {
      std::vector<ValPrediction> predictions;
      const ValMetrics m = Evaluate(model.Scored(), val, &predictions);
      WriteValidationFiles(paths.out, predictions, m, fmt::format("epoch {}", epoch + 1));
      files.AppendEpoch({epoch + 1, EpochLr(sch, epoch), loss, m.mae_px, m.spearman, m.spearman_near});
      SaveCheckpoint(files.LastCheckpoint(), model.critic, model.adam.get(),
                     {epoch + 1, model.step, "", config_yaml, options.Patches()}, model.averaged_or_null());
      WriteTrainingCurves(files.epochs(), paths.out + "/training_curves.png");
      PPC_LOG_INFO("epoch {}/{}: loss {:.4f}, val MAE {:.2f} px, Spearman {:.3f}, near {:.3f} ({} samples < 10 px)",
                   epoch + 1, sch.epochs, loss, m.mae_px, m.spearman, m.spearman_near, m.count_near);
    }
    if (env.IsDistributed()) stop = group.Average(root && stop ? 1.0 : 0.0) > 0;  // rank 0's clock decides
    if (stop) {
      if (StopRequested() && !out_of_time)
        PPC_LOG_INFO("stopping after epoch {} of {}: signal {} asked to; continue with --resume", epoch + 1, sch.epochs,
                     StopSignal());
      else
        PPC_LOG_INFO("stopping after epoch {} of {}: --stop-after-minutes {} reached; continue with --resume",
                     epoch + 1, sch.epochs, paths.stop_after_minutes);
      break;
    }
  }
  progress.Finish();
  summary.steps_done = model.step;
  FillSummary(&summary, files, sch, start_epoch, model.step - first_seq, NowSeconds() - t0, loader.wait_seconds());
  if (!root) return summary;
  if (summary.completed) {  // critic.pt: the weights validation scored (the average when there is one)
    SaveCheckpoint(paths.out + "/critic.pt", model.Scored(), nullptr,
                   {sch.epochs, model.step, "", config_yaml, options.Patches()});
  }
  files.WriteSummary(summary.completed, summary.val_mae_px, summary.val_spearman, summary.val_spearman_near,
                     summary.samples_per_s, summary.data_wait_share, summary.seconds, summary.device);
  return summary;
}

Validation ValidateCritic(const TrainOptions& options, const TrainPaths& paths, const std::string& critic) {
  const std::string critic_path = ResolveCriticCheckpoint(critic);
  TrainOptions o = options;
  CriticContract contract;
  Critic net = LoadCriticForInference(critic_path, &contract);  // samples by the critic's own contract
  o.model = contract.model;
  o.sample.zoom_scale = contract.patch.zoom_scale;
  o.sample.reference_patch = contract.patch.reference_size;
  // A one-object critic is validated on its shards' held-out tail, never on online frames; a pool's
  // validation set is made of online frames of its held-out objects, so it keeps them.
  if (!paths.is_pool()) o.data.online_share = 0;
  o.model.mismatch_head = false;  // validation needs no mismatch targets (the critic keeps its head)
  o.train.mismatch_weight = 0;
  o.Check();
  if (o.train.intra_op_threads > 0) torch::set_num_threads(o.train.intra_op_threads);
  const TrainingData data(o, paths);
  std::vector<Batch> val;
  for (const auto& samples : data.ValidationBatches(o.train.batch_size)) val.push_back(ToBatch(samples, torch::kCPU));
  std::vector<ValPrediction> predictions;
  Validation v{critic_path, Evaluate(net, val, &predictions), NearSpearmanByKind(predictions),
               ComputeFrameRanking(predictions)};
  const ValMetrics& m = v.metrics;
  EnsureDirectory(paths.out);
  WriteValidationFiles(paths.out, predictions, m, std::filesystem::path(critic_path).filename().string());
  nlohmann::json j;
  j["critic"] = critic_path;
  j["val_mae_px"] = m.mae_px;
  j["val_spearman"] = m.spearman;
  j["val_spearman_near"] = m.spearman_near;
  j["count"] = m.count;
  j["count_near"] = m.count_near;
  j["near_by_kind"] = nlohmann::json::object();
  for (const auto& [kind, r] : v.near_by_kind)
    j["near_by_kind"][EnumName(kind)] = {{"spearman", r.spearman}, {"count", r.count}};
  if (v.frame.frames > 0)
    j["frame"] = {{"spearman", v.frame.spearman},
                  {"frames", v.frame.frames},
                  {"pair_order_near", v.frame.pair_order_near},
                  {"pairs_near", v.frame.pairs_near}};
  WriteFileAtomic(paths.out + "/validation.json", j.dump(2) + "\n");
  return v;
}

std::string SummaryLine(const TrainSummary& s, const std::string& what) {
  return fmt::format(
      "ppc_train {}: {} epochs ({}), val MAE {:.2f} px, Spearman {:.3f}, near (<10 px) {:.3f}, "
      "{:.1f} samples/s, data wait {:.0f} %, {:.0f} s on {}",
      what, s.epochs_done, s.completed ? "complete" : "stopped", s.val_mae_px, s.val_spearman, s.val_spearman_near,
      s.samples_per_s, 100 * s.data_wait_share, s.seconds, s.device);
}

}  // namespace ppc
