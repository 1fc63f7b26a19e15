// Sharded refinement (docs/scaling.md): `ppc_eval refine --num-shards N --shard-index I` refines
// the frames whose position k in the sorted list of (scene_id, im_id) frames of the proposals has
// k mod N == I (round robin, so every shard gets frames of every scene; a frame is never split).
// A shard writes a pure BOP results CSV with its rows in the proposals' order and, after it, the
// sidecar `<csv>.shard.json` (ShardManifest) that marks the shard complete and lets `merge` and
// `score` check that a set of shards is exactly one run over one proposals file.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/io/bop/results_csv.h"

namespace ppc {

// What a shard's sidecar records. Hashes are FNV-1a 64 hex digests (ContentHash).
struct ShardManifest {
  int num_shards = 0;
  int shard_index = 0;
  std::string proposals;       // the proposals file as given to refine
  std::string proposals_hash;  // ContentHash of the proposals file's bytes
  size_t proposals_rows = 0;   // data rows of the proposals file
  std::string run_hash;        // what else decides the rows: config, critics, split, batch, --time
  std::string csv_hash;        // ContentHash of the shard CSV's bytes
  std::vector<size_t> rows;    // 0-based proposals row of each CSV data row, in CSV order
};

// FNV-1a 64 of `bytes` as 16 hex digits.
std::string ContentHash(const std::string& bytes);

// "<csv>.shard.json".
std::string SidecarPath(const std::string& csv_path);

// The proposals rows (0-based, ascending) of shard `shard_index` of `num_shards`, by the
// round-robin rule above. Precondition: 0 <= shard_index < num_shards.
std::vector<size_t> ShardRows(const std::vector<PoseEstimate>& proposals, int num_shards, int shard_index);

// The refiner's seed key of a row (Refiner::SeedKey): the frame and the row's place among the
// frame's rows, never its position in the run or batch, so a row refines the same in any shard.
std::pair<uint64_t, uint64_t> FrameSeedKey(int scene_id, int im_id, size_t row_in_frame);

// Writes the sidecar of `csv_path` atomically.
void WriteShardManifest(const ShardManifest& manifest, const std::string& csv_path);

// Reads the sidecar of `csv_path`; IoError naming the sidecar and the field if it is missing,
// not JSON, or a field is absent or of the wrong type or range.
ShardManifest ReadShardManifest(const std::string& csv_path);

// True if `csv_path` and its sidecar exist, the sidecar matches `expected` (everything but
// csv_hash) and the CSV's bytes match its csv_hash; otherwise false with the reason in `why`.
bool ShardComplete(const std::string& csv_path, const ShardManifest& expected, std::string* why);

// A checked set of shards: every shard 0..N-1 of one run exactly once.
struct ShardSet {
  std::vector<std::string> csvs;         // by shard index
  std::vector<ShardManifest> manifests;  // by shard index
};

// `paths` are shard CSVs or folders (a folder stands for every `*.shard.json` sidecar in it).
// IoError naming the file for a missing sidecar, a CSV that does not match its sidecar, a shard of
// other proposals or another run (foreign), a shard given twice, or a missing shard index.
ShardSet CheckShardSet(const std::vector<std::string>& paths);

// The merged CSV text: the shards' lines, byte for byte, in the proposals' order. IoError naming
// the shard for a header or row count that differs from its sidecar.
std::string MergeShardCsvs(const ShardSet& shards);

// The merged rows, parsed (for `score`); same checks as MergeShardCsvs.
std::vector<PoseEstimate> ReadShardedResults(const ShardSet& shards);

}  // namespace ppc
