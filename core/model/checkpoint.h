// Critic checkpoints (ARCHITECTURE.md "Formats"): the weights, the optimiser state, epoch and step,
// the RNG states (the trainer's Rng and torch's CPU generator), the critic's options and the
// resolved run configuration, in one libtorch archive written to a temporary name and renamed.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <string>

#include "core/model/critic.h"

namespace ppc {

struct CheckpointState {
  int64_t epoch = 0;        // epochs completed
  int64_t step = 0;         // optimiser steps completed
  std::string rng_state;    // the trainer's Rng (mt19937_64 text state), "" if none
  std::string config_yaml;  // the resolved configuration of the run
};

// Writes model + optimiser + state to `path` atomically. `optimizer` may be null (weights only);
// `averaged` (optional) is the trainer's exponential moving average of the weights, kept with them.
void SaveCheckpoint(const std::string& path,
                    Critic& critic,
                    torch::optim::Optimizer* optimizer,
                    const CheckpointState& state,
                    Critic* averaged = nullptr);

// Restores weights (and the optimiser state if `optimizer` is non-null, and torch's CPU generator)
// from `path` into a critic built with the same options. IoError naming the path if it is missing,
// a directory, truncated or corrupt ("truncated or corrupt checkpoint") or does not fit (different
// architecture).
// With `averaged`, also the moving average saved beside the weights (IoError if it has none).
CheckpointState LoadCheckpoint(const std::string& path,
                               Critic& critic,
                               torch::optim::Optimizer* optimizer,
                               Critic* averaged = nullptr);

// The `config_yaml` a checkpoint was saved with (the trainer's resolved configuration), read without
// loading the weights; IoError as LoadCheckpoint for a missing, truncated or corrupt file.
std::string ReadCheckpointConfig(const std::string& path);

// Builds the critic a checkpoint was trained with (its stored CriticOptions), loads the weights,
// and returns it in eval() mode on the CPU; `options_out` (optional) receives the options.
Critic LoadCriticForInference(const std::string& path, CriticOptions* options_out = nullptr);

}  // namespace ppc
