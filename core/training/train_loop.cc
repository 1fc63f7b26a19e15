#include "core/training/train_loop.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/model/checkpoint.h"
#include "core/model/critic_files.h"
#include "core/model/tensors.h"
#include "core/model/weights.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/logging.h"
#include "core/util/rng.h"

namespace ppc {
namespace {

// train.init: the weights of a ppc critic whose contract is this run's, except for what training
// may change without touching the weights' shapes or meaning: dropout, and the size the proposal is
// rendered at before the resize to the input (model.render_size, render_supersample), so a critic
// pretrained at one render size can be fine-tuned at another.
void InitFromCritic(const TrainOptions& options, Critic& critic) {
  const std::string& init = options.train.init;
  const std::string path = ResolveCriticCheckpoint(init);
  CriticContract theirs = ReadCriticContract(path);
  CriticOptions model = theirs.model;
  model.dropout = options.model.dropout;  // only training uses it
  if (model.RenderSize() != options.model.RenderSize() ||
      model.render_supersample != options.model.render_supersample) {
    PPC_LOG_INFO("train.init {}: renders proposals at {} px x {} (the critic was trained at {} px x {})", init,
                 options.model.RenderSize(), options.model.render_supersample, model.RenderSize(),
                 model.render_supersample);
  }
  model.render_size = options.model.render_size;
  model.render_supersample = options.model.render_supersample;
  theirs.patch = theirs.patch.RenderedAs(options.Patches());
  const std::string changes = YamlChanges(OptionsToYaml(model), OptionsToYaml(options.model));
  if (!changes.empty()) {
    throw ConfigError(
        fmt::format("train.init {} ({}): its model options differ from this config's (critic -> "
                    "config):{}\nset model.* to the critic's (the generic critic: configs/train/generic.yaml)",
                    init, path, changes));
  }
  const std::string patch = YamlChanges(OptionsToYaml(theirs.patch), OptionsToYaml(options.Patches()));
  if (!patch.empty()) {
    throw ConfigError(
        fmt::format("train.init {} ({}): its patch geometry differs from this config's (critic -> "
                    "config):{}\nset sample.zoom_scale / sample.reference_patch to the critic's",
                    init, path, patch));
  }
  LoadCriticWeights(path, critic);
  PPC_LOG_INFO("initialised the critic from {} ({})", init, path);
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

}  // namespace

Batch ToBatch(const std::vector<TrainingSample>& samples, const torch::Device& device) {
  Batch b;
  std::vector<cv::Mat> obs, rend, seg, mismatch;
  b.target = torch::empty({static_cast<long>(samples.size())}, torch::kFloat32);
  for (size_t i = 0; i < samples.size(); ++i) {
    const TrainingSample& s = samples[i];
    b.target[static_cast<long>(i)] = s.target_px;
    b.target_px.push_back(s.target_px);
    b.true_px.push_back(s.true_px);
    b.proposals.push_back(s.proposal);
    b.groups.push_back(s.group);
    obs.push_back(s.obs);
    rend.push_back(s.rend);
    seg.push_back(s.seg);
    mismatch.push_back(s.mismatch);
  }
  b.obs = RgbToTensor(obs).to(device);
  b.rend = RgbToTensor(rend).to(device);
  b.seg = MapsToTensor(seg).to(device);
  if (!samples[0].mismatch.empty()) b.mismatch = MapsToTensor(mismatch).to(device);
  b.target = b.target.to(device);
  std::vector<int64_t> pa, pb;
  for (size_t i = 0; i < samples.size(); ++i)
    for (size_t j = i + 1; j < samples.size(); ++j)
      if (samples[i].group >= 0 && samples[i].group == samples[j].group) {
        pa.push_back(static_cast<int64_t>(i));
        pb.push_back(static_cast<int64_t>(j));
      }
  if (!pa.empty()) {
    b.pair_a = torch::tensor(pa, torch::kInt64).to(device);
    b.pair_b = torch::tensor(pb, torch::kInt64).to(device);
  }
  return b;
}

CriticLoss ComputeLoss(const CriticOutput& out, const Batch& batch, const ScheduleOptions& sch) {
  CriticLoss loss;
  const double offset = sch.reproj_log_offset_px;
  loss.l1 = offset <= 0 ? torch::l1_loss(out.error_px, batch.target)
                        : torch::l1_loss(torch::log(out.error_px + offset), torch::log(batch.target + offset));
  loss.bce = torch::binary_cross_entropy_with_logits(out.seg_logits, batch.seg);
  loss.total = sch.reproj_weight * loss.l1 + sch.seg_weight * loss.bce;
  if (sch.pair_weight > 0 && batch.pair_a.defined()) {
    const torch::Tensor e = out.error_px.index_select(0, batch.pair_a) - out.error_px.index_select(0, batch.pair_b);
    const torch::Tensor t = batch.target.index_select(0, batch.pair_a) - batch.target.index_select(0, batch.pair_b);
    loss.pair = torch::l1_loss(e, t);
    loss.total = loss.total + sch.pair_weight * loss.pair;
  }
  if (sch.mismatch_weight > 0) {
    loss.total =
        loss.total + sch.mismatch_weight * torch::binary_cross_entropy_with_logits(out.mismatch_logits, batch.mismatch);
  }
  return loss;
}

TrainModel::TrainModel(const TrainOptions& options, const torch::Device& device_in)
    : critic(nullptr), device(device_in) {
  const ScheduleOptions& sch = options.train;
  torch::manual_seed(DeriveSeed(sch.seed, 1));
  critic = Critic(options.model);
  if (!sch.pretrained.empty()) {
    const WeightImportStats st = ImportFlowNet2SWeights(sch.pretrained, critic);
    PPC_LOG_INFO("loaded {} FlowNet2-S tensors from {} ({} unused)", st.loaded, sch.pretrained, st.ignored.size());
  }
  if (!sch.init.empty()) InitFromCritic(options, critic);
  critic->to(device);
  if (sch.weight_average > 0) {  // the moving average starts at the initial weights
    averaged = Critic(options.model);
    averaged->to(device);
    UpdateAverage(averaged, critic, 0.0);  // = a copy
  }
  adam = std::make_unique<torch::optim::Adam>(critic->parameters(),
                                              torch::optim::AdamOptions(sch.lr).weight_decay(sch.weight_decay));
}

StepLosses TrainStep(TrainModel& m, const Batch& batch, const ScheduleOptions& sch, int epoch, int batch_index) {
  const uint64_t seed = DeriveSeed(sch.seed, 2, static_cast<uint64_t>(epoch), static_cast<uint64_t>(batch_index));
  torch::manual_seed(m.rank == 0 ? seed : DeriveSeed(seed, 3, static_cast<uint64_t>(m.rank)));  // dropout
  const CriticOutput out = m.critic->forward(batch.obs, batch.rend);
  const CriticLoss loss = ComputeLoss(out, batch, sch);
  const auto mean = [&m](double v) { return m.average_value ? m.average_value(v) : v; };
  StepLosses r;
  r.loss = mean(loss.total.item<double>());  // the global batch's: every rank stops alike
  if (!std::isfinite(r.loss))
    throw std::runtime_error(
        fmt::format("non-finite loss at epoch {} batch {}; lower train.lr", epoch + 1, batch_index));
  m.adam->zero_grad();
  loss.total.backward();
  if (m.average_gradients) m.average_gradients(m.critic->parameters());
  m.adam->step();
  if (m.average_tensors) {
    std::vector<torch::Tensor> statistics;
    for (const torch::Tensor& b : m.critic->buffers())
      if (b.is_floating_point()) statistics.push_back(b);
    m.average_tensors(statistics);
  }
  ++m.step;
  if (m.averaged) UpdateAverage(m.averaged, m.critic, std::min(sch.weight_average, (1.0 + m.step) / (10.0 + m.step)));
  r.l1 = mean(loss.l1.item<double>());
  r.bce = mean(loss.bce.item<double>());
  return r;
}

double EpochLr(const ScheduleOptions& sch, int epoch) {
  return sch.lr * std::pow(sch.lr_gamma, epoch / sch.lr_step_epochs);
}

double TrainEpoch(TrainModel& m,
                  BatchLoader& loader,
                  const ScheduleOptions& sch,
                  int epoch,
                  const std::function<void(int, double, const StepLosses&)>& on_step) {
  const double lr = EpochLr(sch, epoch);
  for (auto& group : m.adam->param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
  double loss_sum = 0;
  for (int b = 0; b < sch.batches_per_epoch; ++b) {
    const StepLosses losses = TrainStep(m, ToBatch(loader.Next(), m.device), sch, epoch, b);
    loss_sum += losses.loss;
    if (on_step) on_step(b, lr, losses);
  }
  return loss_sum / sch.batches_per_epoch;
}

ValMetrics Evaluate(Critic& critic, const std::vector<Batch>& val, std::vector<ValPrediction>* predictions) {
  torch::NoGradGuard no_grad;
  critic->eval();
  predictions->clear();
  for (const Batch& b : val) {
    const torch::Tensor e = critic->EstimateError(b.obs, b.rend).to(torch::kCPU).to(torch::kDouble).contiguous();
    for (size_t i = 0; i < b.proposals.size(); ++i) {
      const Proposal& p = b.proposals[i];
      predictions->push_back(
          {p.kind, p.magnitude, b.true_px[i], b.target_px[i], e[static_cast<long>(i)].item<double>(), b.groups[i]});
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

}  // namespace ppc
