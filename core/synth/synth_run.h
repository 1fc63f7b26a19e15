// The files of one generator run in its --out folder: resolved_config.yaml, the configuration alone
// (a datagen YAML that ppc_datagen --config and ppc_train's online frames read back as is), and
// run.yaml, the record of the run (format, seed, shard count, the --like split, target objects)
// kept apart from it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/synth/datagen_options.h"

namespace ppc {

struct SynthRunRecord {
  std::string format = "hdf5";  // hdf5 | bop
  uint64_t seed = 1;
  int num_shards = 0;
  std::string like;             // the BOP split a Phong twin was made of ("" = none)
  std::vector<int> obj_ids;     // target objects (none for --like)
};

// Writes OUT/resolved_config.yaml and OUT/run.yaml (atomically) and returns the shards' config
// hash: YamlHash of the options with the record under a `run` key (the single file of ppc before
// the split, so shards made before and after it carry the same hash).
std::string WriteSynthRunFiles(const DatagenOptions& options, const SynthRunRecord& record, const std::string& out);

}  // namespace ppc
