// The critic and train sections of `ppc_eval bench` (eval/bench_sections.h).
#include <torch/torch.h>

#include <cstring>

#include "core/model/critic.h"
#include "core/util/check.h"
#include "core/util/progress.h"
#include "eval/bench_sections.h"
#include "train/batch_loader.h"
#include "train/training_data.h"

namespace ppc {
namespace {

// CUDA when the eval config allows it and one is present, else the CPU.
torch::Device BenchDevice(const BenchContext& ctx) {
  return ctx.eval.critic.device != "cpu" && torch::cuda::is_available() ? torch::kCUDA : torch::kCPU;
}

// Median wall ms per sample of a no-grad forward pass of a random critic on random patches; the
// copy of the output to the CPU inside the timing makes it include a GPU's queued work.
double ForwardMsPerSample(const CriticOptions& co, int batch, int repeats, const torch::Device& device) {
  torch::NoGradGuard no_grad;
  Critic critic(co);
  critic->to(device);
  critic->eval();
  const long s = co.input_size;
  const torch::Tensor obs = torch::rand({batch, 3, s, s}).to(device);
  const torch::Tensor rend = torch::rand({batch, 3, s, s}).to(device);
  critic->forward(obs, rend).error_px.to(torch::kCPU);  // warm-up (allocations, kernel choice)
  std::vector<double> ms;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = NowSeconds();
    critic->forward(obs, rend).error_px.to(torch::kCPU);
    ms.push_back(1000.0 * (NowSeconds() - t0));
  }
  return Median(ms) / batch;
}

// A training batch as tensors on `device`, converted as ppc_train does (RGB uint8 -> [0, 1]).
struct TensorBatch {
  torch::Tensor obs, rend, seg, target;
};

torch::Tensor Images(const std::vector<TrainingSample>& samples, bool rendered) {
  const int s = samples[0].obs.rows;
  torch::Tensor t = torch::empty({static_cast<long>(samples.size()), s, s, 3}, torch::kUInt8);
  for (size_t i = 0; i < samples.size(); ++i) {
    const cv::Mat m = (rendered ? samples[i].rend : samples[i].obs).clone();  // continuous
    std::memcpy(t[static_cast<long>(i)].data_ptr(), m.data, static_cast<size_t>(s) * s * 3);
  }
  return t.permute({0, 3, 1, 2}).to(torch::kFloat32).div_(255.0);
}

TensorBatch ToTensors(const std::vector<TrainingSample>& samples, const torch::Device& device) {
  const long n = static_cast<long>(samples.size());
  const int g = samples[0].seg.rows;
  TensorBatch b;
  b.seg = torch::empty({n, 1, g, g}, torch::kFloat32);
  b.target = torch::empty({n}, torch::kFloat32);
  for (long i = 0; i < n; ++i) {
    const cv::Mat seg = samples[static_cast<size_t>(i)].seg.clone();
    std::memcpy(b.seg[i].data_ptr(), seg.data, static_cast<size_t>(g) * g * sizeof(float));
    b.target[i] = samples[static_cast<size_t>(i)].target_px;
  }
  b.obs = Images(samples, false).to(device);
  b.rend = Images(samples, true).to(device);
  b.seg = b.seg.to(device);
  b.target = b.target.to(device);
  return b;
}

// One optimiser step of the paper's loss (0.01 L1 + 0.3 BCE by default); returns the loss.
double Step(Critic& critic, torch::optim::Adam& adam, const TensorBatch& b, const ScheduleOptions& sch) {
  const CriticOutput out = critic->forward(b.obs, b.rend);
  const torch::Tensor loss = sch.reproj_weight * torch::l1_loss(out.error_px, b.target) +
                             sch.seg_weight * torch::binary_cross_entropy_with_logits(out.seg_logits, b.seg);
  adam.zero_grad();
  loss.backward();
  adam.step();
  return loss.item<double>();
}

}  // namespace

nlohmann::json BenchCritic(BenchContext& ctx) {
  const torch::Device device = BenchDevice(ctx);
  CriticOptions paper;
  paper.backbone = "flownets";
  paper.input_size = 512;
  paper.width = 1.0;
  paper.fc_hidden = 1024;
  const CriticOptions& cpu = ctx.train.model;
  const int n = ctx.options.critic_batch, r = ctx.options.repeats;
  nlohmann::json j;
  j["critic_device"] = device.str();
  j["critic_batch_size"] = n;
  j["critic_cpu_profile_input_size"] = cpu.input_size;
  j["critic_cpu_profile_width"] = cpu.width;
  j["critic_forward_ms_cpu_profile"] = ForwardMsPerSample(cpu, 1, r, device);
  j["critic_forward_ms_cpu_profile_batch"] = ForwardMsPerSample(cpu, n, r, device);
  j["critic_forward_ms_paper_profile"] = ForwardMsPerSample(paper, 1, r, device);
  j["critic_forward_ms_paper_profile_batch"] = ForwardMsPerSample(paper, n, r, device);
  return j;
}

nlohmann::json BenchTrain(BenchContext& ctx) {
  const TrainOptions& to = ctx.train;
  const ScheduleOptions& sch = to.train;
  TrainPaths paths;
  paths.dataset = ctx.options.dataset;
  paths.obj_id = ctx.options.obj_id;
  paths.shards = EnsureBenchShards(ctx);
  paths.out = ctx.scratch + "/train";
  if (sch.intra_op_threads > 0) torch::set_num_threads(sch.intra_op_threads);
  const torch::Device device = BenchDevice(ctx);
  const TrainingData data(to, paths);
  torch::manual_seed(sch.seed);
  Critic critic(to.model);
  critic->to(device);
  critic->train();
  torch::optim::Adam adam(critic->parameters(), torch::optim::AdamOptions(sch.lr).weight_decay(sch.weight_decay));
  const int n = ctx.options.train_batches;
  double loop_s = 0, wait_s = 0, fill_s = 0, alone_s = 0;
  {  // the ppc_train loop: workers build batches ahead while the trainer steps. Each loop step is
     // followed by a step on one fixed batch (forward+backward+step alone, no data), interleaved so
     // that load from other processes hits both alike.
    BatchLoader loader(n + 1, to.data.workers, to.data.prefetch_batches, [&data] { return data.MakeWorker(); },
                       [&data](SampleWorker& w, int64_t seq) { return data.TrainBatch(w, 0, seq); });
    const TensorBatch fixed = ToTensors(loader.Next(), device);
    fill_s = loader.wait_seconds();
    Step(critic, adam, fixed, sch);  // warm-up step, untimed
    for (int b = 0; b < n; ++b) {
      const double t0 = NowSeconds();
      Step(critic, adam, ToTensors(loader.Next(), device), sch);
      const double t1 = NowSeconds();
      Step(critic, adam, fixed, sch);
      loop_s += t1 - t0;
      alone_s += NowSeconds() - t1;
    }
    wait_s = loader.wait_seconds() - fill_s;
  }
  const std::unique_ptr<SampleWorker> worker = data.MakeWorker();  // building alone, one thread
  const double t2 = NowSeconds();
  data.TrainBatch(*worker, 1, 0);
  const double build_s = NowSeconds() - t2;
  const double samples = static_cast<double>(n) * sch.batch_size;
  nlohmann::json j;
  j["train_device"] = device.str();
  j["train_batch_size"] = sch.batch_size;
  j["train_batches_timed"] = n;
  j["train_workers"] = to.data.workers;
  j["train_torch_threads"] = torch::get_num_threads();
  j["train_samples_per_s"] = samples / loop_s;
  j["train_fwd_bwd_samples_per_s"] = samples / alone_s;
  j["train_data_wait_share"] = wait_s / loop_s;
  j["train_loop_vs_fwd_bwd_ratio"] = loop_s / alone_s;
  j["train_step_ms_alone"] = 1000.0 * alone_s / n;
  j["train_batch_build_ms_alone"] = 1000.0 * build_s;
  j["train_first_batch_wait_s"] = fill_s;
  return j;
}

}  // namespace ppc
