// Data-parallel training over torch's c10d: one process per rank, gradients all-reduced through a
// ProcessGroupGloo (CPU tensors; CUDA gradients are staged through host memory, so the same path
// works on a GPU node with any libtorch that has Gloo). Every rank builds its own contiguous share
// of each global batch from the same seed stream (train/training_data.h), so a run at world size W
// sees exactly the samples of a one-process run at the same global batch, and `--resume` works at
// any world size. Rank 0 writes logs, curves and checkpoints (docs/scaling.md).
//
// Rank and world size come from the environment, torchrun's names first, then Slurm's:
//   RANK, WORLD_SIZE, MASTER_ADDR (default 127.0.0.1), MASTER_PORT (default 29500)
//   SLURM_PROCID, SLURM_NTASKS (+ MASTER_ADDR/MASTER_PORT; with several nodes MASTER_ADDR is required)
// Neither set, or a world size of 1: a single process, no process group.
#pragma once

#include <torch/torch.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace ppc {

struct DistributedEnv {
  int rank = 0;
  int world_size = 1;
  std::string master_addr = "127.0.0.1";
  int master_port = 29500;
  std::string source = "single process";  // which variables gave rank and world size

  bool IsDistributed() const { return world_size > 1; }
};

// Reads the variables above; ConfigError naming the variable for a non-number, a rank outside
// [0, world size) or several Slurm nodes without MASTER_ADDR.
DistributedEnv DistributedEnvFromEnvironment();

// Whether this build can form a process group (libgloo-dev headers found by CMake).
bool DistributedAvailable();

// The ranks' collective operations; with world size 1 every call is a no-op.
class ProcessGroup {
 public:
  // Rendezvous through a TCPStore at MASTER_ADDR:MASTER_PORT served by rank 0; waits up to
  // `timeout` for the other ranks (and for each later collective).
  explicit ProcessGroup(const DistributedEnv& env, std::chrono::milliseconds timeout = std::chrono::minutes(30));
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return env_.rank; }
  int world_size() const { return env_.world_size; }
  bool is_root() const { return env_.rank == 0; }

  // Replaces each defined gradient of `params` by the mean over the ranks (one flattened
  // all-reduce per call).
  void AverageGradients(const std::vector<torch::Tensor>& params);
  // Replaces each of `tensors` by its mean over the ranks, in place (BatchNorm's running statistics).
  void AverageTensors(const std::vector<torch::Tensor>& tensors);
  // Copies rank 0's values of `tensors` into every rank's (in place).
  void Broadcast(const std::vector<torch::Tensor>& tensors);
  // The mean of `value` over the ranks.
  double Average(double value);
  // Returns when every rank has called it.
  void Barrier();

 private:
  struct Impl;
  DistributedEnv env_;
  std::unique_ptr<Impl> impl_;
};

// The contiguous share [begin, end) of a global batch of `batch_size` that `rank` builds; UsageError
// when batch_size is not a multiple of world_size (the ranks' means would weigh samples unevenly).
std::pair<int, int> BatchShare(int batch_size, int rank, int world_size);

}  // namespace ppc
