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

// What ppc_datagen writes: HDF5 training shards, one folder per object, or a BOP split.
enum class SynthFormat { kHdf5, kBop };

inline const EnumNameTable<SynthFormat>& EnumNames(SynthFormat) {
  static const EnumNameTable<SynthFormat> names = {{SynthFormat::kHdf5, "hdf5"}, {SynthFormat::kBop, "bop"}};
  return names;
}

struct SynthRunRecord {
  SynthFormat format = SynthFormat::kHdf5;
  uint64_t seed = 1;
  int num_shards = 0;
  std::string like;          // the BOP split a Phong twin was made of ("" = none)
  std::vector<int> obj_ids;  // target objects (none for --like)
  // HDF5: hashes that finished shards of this folder carry although they are this run's, made by an
  // earlier ppc whose hash differed (AcceptedShardHashes); kept in run.yaml so that later runs know them.
  std::vector<std::string> earlier_shard_hashes;
};

// The record as run.yaml holds it.
YAML::Node RecordToYaml(const SynthRunRecord& record);

// IoError if OUT, a BOP split, holds finished scenes (a scene_gt.json) made with another
// configuration or record (seed, objects, ...) than these: they would be kept and reported finished
// under run files that do not describe them. Nothing to check in a new folder.
void CheckSplitMadeAlike(const std::string& out, const DatagenOptions& options, const SynthRunRecord& record);

// The config hash of HDF5 shards: YamlHash of the options with the record under a `run` key, less
// the target objects (an object's frames do not depend on which other objects the run made, so
// `--obj 1,2` reuses the finished shards of an earlier `--obj 1,2,3,4` run).
std::string ShardConfigHash(const DatagenOptions& options, const SynthRunRecord& record);

// What finished HDF5 shards in OUT may carry and still be these shards, read from OUT's run files
// before they are replaced: the hash of this run, and the hash that the earlier run of OUT gave its
// shards when that run is this one (configuration equal, keys ppc gained since at their defaults,
// the same record but for the target objects). ppc before ShardConfigHash hashed the whole record,
// ppc before run.yaml kept the record in resolved_config.yaml: both are still recognised.
// `changes` lists how the earlier run differs from this one (empty: no earlier run, or the same),
// for the error about a shard that is not accepted.
struct ShardHashes {
  std::vector<std::string> accepted;
  std::string changes;
};
ShardHashes AcceptedShardHashes(const std::string& out, const DatagenOptions& options, const SynthRunRecord& record);

// Writes OUT/resolved_config.yaml and OUT/run.yaml (atomically) and returns ShardConfigHash.
std::string WriteSynthRunFiles(const DatagenOptions& options, const SynthRunRecord& record, const std::string& out);

}  // namespace ppc
