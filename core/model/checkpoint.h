// Critic checkpoints (ARCHITECTURE.md "Formats"): the weights, the optimiser state, epoch and step,
// the RNG states (the trainer's Rng and torch's CPU generator), the critic's contract (its model
// options and its patch geometry, core/geometry/patch_geometry.h) and the resolved run
// configuration, in one libtorch archive written to a temporary name and renamed.
// Checkpoints written before the patch geometry record (issue 16) still load: their geometry is
// taken from their config_yaml (sample.zoom_scale, sample.reference_patch) with a `warning:` line;
// `ppc_eval upgrade-critic` rewrites such a critic.pt with the record.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <optional>
#include <string>

#include "core/geometry/patch_geometry.h"
#include "core/model/critic.h"

namespace ppc {

// What a critic needs to be used on any object: its network options and the patches it reads.
struct CriticContract {
  CriticOptions model;
  PatchGeometry patch;
  // sample.colour_match of the run that trained it (its config_yaml): how its observed patches were
  // mapped, which refinement's critic.colour_match "auto" repeats; "off" when the config has none.
  std::string colour_match = "off";
};

struct CheckpointState {
  int64_t epoch = 0;        // epochs completed
  int64_t step = 0;         // optimiser steps completed
  std::string rng_state;    // the trainer's Rng (mt19937_64 text state), "" if none
  std::string config_yaml;  // the resolved configuration of the run
  PatchGeometry patch;      // the critic's patch geometry (must fit its model options)
};

// Writes model + optimiser + state to `path` atomically. `optimizer` may be null (weights only);
// `averaged` (optional) is the trainer's exponential moving average of the weights, kept with them.
// Precondition: state.patch fits critic->options() (input size, render size, supersampling).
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
// state.patch is the checkpoint's patch geometry as trained (with its own model options), which may
// render at another size than `critic` (a resume with a changed render size: train/trainer.cc).
CheckpointState LoadCheckpoint(const std::string& path,
                               Critic& critic,
                               torch::optim::Optimizer* optimizer,
                               Critic* averaged = nullptr);

// The `config_yaml` a checkpoint was saved with (the trainer's resolved configuration), read without
// loading the weights; IoError as LoadCheckpoint for a missing, truncated or corrupt file.
std::string ReadCheckpointConfig(const std::string& path);

// The contract stored in the checkpoint at `path` (no weights are loaded). IoError naming the path
// if it is no ppc checkpoint, or if it is an old one whose config does not give the geometry.
CriticContract ReadCriticContract(const std::string& path);

// The weights a checkpoint is used with, loaded into `critic` (built with the checkpoint's model
// options; torch's generator is left alone): its moving average when it holds one (what validation
// scored: a last.pt of a run stopped before its end, such as the generic pretraining between
// sessions), else its weights. Returns the checkpoint's contract. IoError as LoadCheckpoint.
CriticContract LoadCriticWeights(const std::string& path, Critic& critic);

// Builds the critic a checkpoint was trained with (its stored CriticOptions), loads the weights it
// is used with (LoadCriticWeights), and returns it in eval() mode on the CPU; `contract_out`
// (optional) receives its contract.
Critic LoadCriticForInference(const std::string& path, CriticContract* contract_out = nullptr);

// Rewrites the weights-only checkpoint `in` (a critic.pt) to `out` with the patch geometry record:
// the stored one, or for an old checkpoint the one of its config_yaml, where `zoom_scale` and
// `reference_size` (when given) replace or supply the config's. IoError if `in` holds an optimiser
// state (a last.pt: resuming with the current ppc_train rewrites it). Returns the contract written.
CriticContract UpgradeCheckpoint(const std::string& in,
                                 const std::string& out,
                                 std::optional<double> zoom_scale = std::nullopt,
                                 std::optional<int> reference_size = std::nullopt);

}  // namespace ppc
