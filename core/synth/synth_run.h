// The files of one generator run in its --out folder: resolved_config.yaml, the configuration alone
// (a datagen YAML that ppc_datagen --config and ppc_train's online frames read back as is), and
// run.yaml, the record of the run (format, seed, shard count, the --like split, target objects)
// kept apart from it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/synth/datagen_options.h"

namespace ppc {

struct SynthRunRecord {
  std::string format = "hdf5";  // hdf5 | bop
  uint64_t seed = 1;
  int num_shards = 0;
  std::string like;             // the BOP split a Phong twin was made of ("" = none)
  std::vector<int> obj_ids;     // target objects (none for --like)
};

// The record as run.yaml holds it.
YAML::Node RecordToYaml(const SynthRunRecord& record);

// IoError if OUT, a BOP split, holds finished scenes (a scene_gt.json) made with another
// configuration or record (seed, objects, ...) than these: they would be kept and reported finished
// under run files that do not describe them. Nothing to check in a new folder.
void CheckSplitMadeAlike(const std::string& out, const DatagenOptions& options, const SynthRunRecord& record);

// Writes OUT/resolved_config.yaml and OUT/run.yaml (atomically) and returns the shards' config
// hash: YamlHash of the options with the record under a `run` key (the single file of ppc before
// the split, so shards made before and after it carry the same hash).
std::string WriteSynthRunFiles(const DatagenOptions& options, const SynthRunRecord& record, const std::string& out);

}  // namespace ppc
