// The critic and train sections of `ppc_eval bench` (eval/bench_sections.h).
#include <torch/torch.h>

#include "core/model/critic.h"
#include "core/model/device.h"
#include "core/training/batch_loader.h"
#include "core/training/train_loop.h"
#include "core/training/training_data.h"
#include "core/util/check.h"
#include "core/util/progress.h"
#include "eval/bench_sections.h"

namespace ppc {
namespace {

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

}  // namespace

nlohmann::json BenchCritic(BenchContext& ctx) {
  const torch::Device device = PickDevice(ctx.eval.critic.device, "critic.device");
  CriticOptions paper;
  paper.backbone = Backbone::kFlowNetS;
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
  const torch::Device device = PickDevice(sch.device, "train.device");
  const TrainingData data(to, paths);
  TrainModel model(to, device);  // what ppc_train trains, stepped by its TrainStep
  const int n = ctx.options.train_batches;
  double loop_s = 0, wait_s = 0, fill_s = 0, alone_s = 0;
  {  // the ppc_train loop: workers build batches ahead while the trainer steps. Each loop step is
     // followed by a step on one fixed batch (forward+backward+step alone, no data), interleaved so
     // that load from other processes hits both alike.
    BatchLoader loader(
        n + 1, to.data.workers, to.data.prefetch_batches, [&data] { return data.MakeWorker(); },
        [&data](SampleWorker& w, int64_t seq) { return data.TrainBatch(w, 0, seq); });
    const Batch fixed = ToBatch(loader.Next(), device);
    fill_s = loader.wait_seconds();
    TrainStep(model, fixed, sch, 0, 0);  // warm-up step, untimed
    for (int b = 0; b < n; ++b) {
      const double t0 = NowSeconds();
      TrainStep(model, ToBatch(loader.Next(), device), sch, 0, b + 1);
      const double t1 = NowSeconds();
      TrainStep(model, fixed, sch, 0, b + 1);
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
