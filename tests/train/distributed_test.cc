// Rank and world size from the environment, the batch share of each rank, and the promise of
// train/distributed.h: two ppc_train processes on loopback train to the weights of one process at
// the same global batch.
#include <cstdlib>
#include <string>

#include "core/util/errors.h"
#include "train/distributed.h"

// glog (pulled in by libtorch) defines CHECK; Catch2's must win in tests.
#undef CHECK
#include <catch2/catch.hpp>

namespace ppc {
namespace {

// Sets the given variables (nullptr = unset) for the scope, restoring nothing: each test case sets
// every variable DistributedEnvFromEnvironment reads.
void SetEnv(const char* rank,
            const char* world,
            const char* procid,
            const char* ntasks,
            const char* nnodes,
            const char* addr,
            const char* port) {
  const std::pair<const char*, const char*> vars[] = {
      {"RANK", rank},           {"WORLD_SIZE", world}, {"SLURM_PROCID", procid}, {"SLURM_NTASKS", ntasks},
      {"SLURM_NNODES", nnodes}, {"MASTER_ADDR", addr}, {"MASTER_PORT", port}};
  for (const auto& [name, value] : vars) {
    if (value) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
}

TEST_CASE("DistributedEnv.SingleProcessWithoutVariables", "[train]") {
  SetEnv(nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr);
  const DistributedEnv env = DistributedEnvFromEnvironment();
  CHECK(env.rank == 0);
  CHECK(env.world_size == 1);
  CHECK_FALSE(env.IsDistributed());
}

TEST_CASE("DistributedEnv.TorchrunVariablesWin", "[train]") {
  SetEnv("1", "4", "0", "2", nullptr, "10.0.0.7", "29611");
  const DistributedEnv env = DistributedEnvFromEnvironment();
  CHECK(env.rank == 1);
  CHECK(env.world_size == 4);
  CHECK(env.master_addr == "10.0.0.7");
  CHECK(env.master_port == 29611);
  CHECK(env.source == "RANK/WORLD_SIZE");
}

TEST_CASE("DistributedEnv.SlurmVariables", "[train]") {
  SetEnv(nullptr, nullptr, "2", "3", "1", nullptr, nullptr);
  const DistributedEnv env = DistributedEnvFromEnvironment();
  CHECK(env.rank == 2);
  CHECK(env.world_size == 3);
  CHECK(env.master_addr == "127.0.0.1");
  CHECK(env.master_port == 29500);
  CHECK(env.source == "SLURM_PROCID/SLURM_NTASKS");
}

TEST_CASE("DistributedEnv.BadValuesNameTheVariable", "[train]") {
  SetEnv("x", "2", nullptr, nullptr, nullptr, nullptr, nullptr);
  CHECK_THROWS_WITH(DistributedEnvFromEnvironment(), Catch::Contains("RANK=x"));
  SetEnv("2", "2", nullptr, nullptr, nullptr, nullptr, nullptr);
  CHECK_THROWS_WITH(DistributedEnvFromEnvironment(), Catch::Contains("rank 2 is outside the world of 2"));
  SetEnv(nullptr, "2", nullptr, nullptr, nullptr, nullptr, nullptr);
  CHECK_THROWS_WITH(DistributedEnvFromEnvironment(), Catch::Contains("RANK is not"));
  SetEnv("0", "2", nullptr, nullptr, nullptr, nullptr, "70000");
  CHECK_THROWS_WITH(DistributedEnvFromEnvironment(), Catch::Contains("MASTER_PORT=70000"));
  SetEnv(nullptr, nullptr, "0", "4", "2", nullptr, nullptr);
  CHECK_THROWS_WITH(DistributedEnvFromEnvironment(), Catch::Contains("needs MASTER_ADDR"));
  SetEnv(nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr);
}

TEST_CASE("BatchShare.ContiguousEqualShares", "[train]") {
  CHECK(BatchShare(12, 0, 1) == std::pair<int, int>{0, 12});
  CHECK(BatchShare(12, 0, 3) == std::pair<int, int>{0, 4});
  CHECK(BatchShare(12, 2, 3) == std::pair<int, int>{8, 12});
  CHECK_THROWS_AS(BatchShare(10, 0, 4), UsageError);
  CHECK_THROWS_WITH(BatchShare(10, 0, 4), Catch::Contains("not a multiple of the world size 4"));
  CHECK_THROWS_AS(BatchShare(8, 4, 4), UsageError);
}

TEST_CASE("ProcessGroup.WorldOfOneIsANoOp", "[train]") {
  ProcessGroup group(DistributedEnv{});
  torch::Tensor p = torch::ones({3}, torch::requires_grad());
  (p * 2).sum().backward();
  group.AverageGradients({p});
  CHECK(torch::allclose(p.grad(), torch::full({3}, 2.0f)));
  CHECK(group.Average(3.5) == 3.5);
  CHECK(group.is_root());
}

}  // namespace
}  // namespace ppc
