// The ppc_datagen run: configuration, dataset, backgrounds and renderer set up, the shards of this
// run built (HDF5 shards or a BOP split), resolved_config.yaml and run.yaml written (core/synth/synth_run.h),
// a summary returned.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/synth/synth_run.h"

namespace ppc {

// Command-line arguments of ppc_datagen (ARCHITECTURE.md contract).
struct DatagenArgs {
  std::string config;                       // --config YAML (configs/datagen/*.yaml)
  std::string dataset;                      // --dataset BOP root (models/models_info.json)
  std::vector<int> obj_ids;                 // --obj: target objects (not with --like)
  std::string like;                         // --like ROOT/SPLIT: the Phong twin of that BOP split (datagen/bop_twin.h)
  std::string out;                          // --out folder (HDF5: shard folders per object; BOP: the split folder)
  std::string backgrounds;                  // --backgrounds photo folder; empty: procedural
  SynthFormat format = SynthFormat::kHdf5;  // --format hdf5|bop
  int shard_index = -1;                     // --shard-index: build only this shard (-1: all)
  int num_shards = 0;                       // --num-shards: shard count (0: from output.frames_per_shard)
  int frames = 0;                           // --frames: overrides output.frames (0: keep)
  uint64_t seed = 1;                        // --seed
  std::vector<std::string> overrides;       // --set key.path=value
};

struct DatagenSummary {
  int shards_built = 0, shards_skipped = 0;
  int64_t frames = 0, occluded_frames = 0;
  double seconds = 0.0, frames_per_s = 0.0;
  std::string gl_renderer;
};

// Runs ppc_datagen. Throws IoError/ConfigError/RenderError naming the file or key on bad input.
// Test hook: the environment variable PPC_DATAGEN_ABORT_AFTER_FRAMES=k ends the process with exit
// code 75 (std::_Exit, no clean-up, like a kill) after k generated frames.
DatagenSummary RunDatagen(const DatagenArgs& args);

}  // namespace ppc
