#include "train/distributed.h"

#include <fmt/format.h>
#include <cerrno>
#include <cstdlib>
#include <limits>

#include "core/util/errors.h"

#ifdef PPC_HAVE_GLOO
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#endif

namespace ppc {
namespace {

const char* Get(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

int ParseInt(const char* name, const char* value, int lo, int hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(value, &end, 10);
  if (errno != 0 || end == value || *end != '\0' || v < lo || v > hi)
    throw ConfigError(fmt::format("environment variable {}={}: expected an integer in [{}, {}]", name, value, lo, hi));
  return static_cast<int>(v);
}

}  // namespace

DistributedEnv DistributedEnvFromEnvironment() {
  DistributedEnv env;
  constexpr int kMax = std::numeric_limits<int>::max();
  if (const char* world = Get("WORLD_SIZE")) {
    env.world_size = ParseInt("WORLD_SIZE", world, 1, kMax);
    const char* rank = Get("RANK");
    if (!rank && env.world_size > 1) throw ConfigError(fmt::format("WORLD_SIZE={} is set but RANK is not", world));
    env.rank = rank ? ParseInt("RANK", rank, 0, kMax) : 0;
    env.source = "RANK/WORLD_SIZE";
  } else if (const char* ntasks = Get("SLURM_NTASKS")) {
    env.world_size = ParseInt("SLURM_NTASKS", ntasks, 1, kMax);
    const char* procid = Get("SLURM_PROCID");
    env.rank = procid ? ParseInt("SLURM_PROCID", procid, 0, kMax) : 0;
    env.source = "SLURM_PROCID/SLURM_NTASKS";
    const char* nodes = Get("SLURM_NNODES");
    if (env.world_size > 1 && nodes && ParseInt("SLURM_NNODES", nodes, 1, kMax) > 1 && !Get("MASTER_ADDR"))
      throw ConfigError(
          fmt::format("SLURM_NNODES={}: a training over several nodes needs MASTER_ADDR (the host of "
                      "task 0, e.g. $(scontrol show hostnames $SLURM_NODELIST | head -n 1))",
                      nodes));
  }
  if (env.rank >= env.world_size)
    throw ConfigError(
        fmt::format("rank {} is outside the world of {} processes ({})", env.rank, env.world_size, env.source));
  if (const char* addr = Get("MASTER_ADDR")) env.master_addr = addr;
  if (const char* port = Get("MASTER_PORT")) env.master_port = ParseInt("MASTER_PORT", port, 1, 65535);
  return env;
}

std::pair<int, int> BatchShare(int batch_size, int rank, int world_size) {
  if (world_size < 1 || rank < 0 || rank >= world_size)
    throw UsageError(fmt::format("rank {} of a world of {} processes", rank, world_size));
  if (batch_size % world_size != 0)
    throw UsageError(
        fmt::format("train.batch_size {} is not a multiple of the world size {}: every rank must build "
                    "the same number of samples of each global batch",
                    batch_size, world_size));
  const int share = batch_size / world_size;
  return {rank * share, (rank + 1) * share};
}

#ifdef PPC_HAVE_GLOO

bool DistributedAvailable() { return true; }

struct ProcessGroup::Impl {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

ProcessGroup::ProcessGroup(const DistributedEnv& env, std::chrono::milliseconds timeout) : env_(env) {
  if (!env_.IsDistributed()) return;
  impl_ = std::make_unique<Impl>();
  try {
    c10d::TCPStoreOptions so;
    so.port = static_cast<uint16_t>(env_.master_port);
    so.isServer = env_.rank == 0;
    so.numWorkers = env_.world_size;
    so.waitWorkers = true;
    so.timeout = timeout;
    impl_->store = c10::make_intrusive<c10d::TCPStore>(env_.master_addr, so);
    auto options = c10d::ProcessGroupGloo::Options::create();
    options->timeout = timeout;
    // The device binds to the address this host reaches the master through (loopback on one node).
    options->devices.push_back(env_.master_addr == "127.0.0.1" || env_.master_addr == "localhost"
                                   ? c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1")
                                   : c10d::ProcessGroupGloo::createDefaultDevice());
    impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, env_.rank, env_.world_size, options);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("rank {} of {}: cannot form the process group at {}:{} ({}): {}", env_.rank,
                                         env_.world_size, env_.master_addr, env_.master_port, env_.source, e.what()));
  }
}

void ProcessGroup::AverageGradients(const std::vector<torch::Tensor>& params) {
  if (!impl_) return;
  std::vector<torch::Tensor> grads;
  for (const torch::Tensor& p : params)
    if (p.grad().defined()) grads.push_back(p.grad());
  if (grads.empty()) return;
  std::vector<torch::Tensor> flat;
  for (const torch::Tensor& g : grads) flat.push_back(g.detach().to(torch::kCPU).reshape({-1}));
  std::vector<torch::Tensor> buffer{torch::cat(flat)};
  impl_->group->allreduce(buffer)->wait();
  buffer[0].div_(env_.world_size);
  int64_t offset = 0;
  for (torch::Tensor& g : grads) {
    const int64_t n = g.numel();
    g.copy_(buffer[0].slice(0, offset, offset + n).view(g.sizes()));
    offset += n;
  }
}

void ProcessGroup::AverageTensors(const std::vector<torch::Tensor>& tensors) {
  if (!impl_ || tensors.empty()) return;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> flat;
  for (const torch::Tensor& t : tensors) flat.push_back(t.detach().to(torch::kCPU).to(torch::kFloat64).reshape({-1}));
  std::vector<torch::Tensor> buffer{torch::cat(flat)};
  impl_->group->allreduce(buffer)->wait();
  buffer[0].div_(env_.world_size);
  int64_t offset = 0;
  for (const torch::Tensor& t : tensors) {
    const int64_t n = t.numel();
    t.detach().copy_(buffer[0].slice(0, offset, offset + n).view(t.sizes()));
    offset += n;
  }
}

void ProcessGroup::Broadcast(const std::vector<torch::Tensor>& tensors) {
  if (!impl_) return;
  torch::NoGradGuard no_grad;
  for (const torch::Tensor& t : tensors) {
    std::vector<torch::Tensor> one{t.detach().to(torch::kCPU).contiguous()};
    impl_->group->broadcast(one)->wait();
    t.detach().copy_(one[0]);
  }
}

double ProcessGroup::Average(double value) {
  if (!impl_) return value;
  std::vector<torch::Tensor> one{torch::full({1}, value, torch::kFloat64)};
  impl_->group->allreduce(one)->wait();
  return one[0].item<double>() / env_.world_size;
}

void ProcessGroup::Barrier() {
  if (impl_) impl_->group->barrier()->wait();
}

#else  // no Gloo headers at build time

bool DistributedAvailable() { return false; }

struct ProcessGroup::Impl {};

ProcessGroup::ProcessGroup(const DistributedEnv& env, std::chrono::milliseconds) : env_(env) {
  if (env_.IsDistributed())
    throw ConfigError(
        fmt::format("{} asks for {} processes, but this ppc was built without Gloo (install "
                    "libgloo-dev, tools/install_deps.sh does, and rebuild)",
                    env_.source, env_.world_size));
}
void ProcessGroup::AverageGradients(const std::vector<torch::Tensor>&) {}
void ProcessGroup::AverageTensors(const std::vector<torch::Tensor>&) {}
void ProcessGroup::Broadcast(const std::vector<torch::Tensor>&) {}
double ProcessGroup::Average(double value) { return value; }
void ProcessGroup::Barrier() {}

#endif

ProcessGroup::~ProcessGroup() = default;

}  // namespace ppc
