// `ppc_eval merge --out FILE SHARD.csv|DIR ...` (docs/scaling.md): joins the shard CSVs of one
// sharded `ppc_eval refine` run back into the proposals' order. The merged file is byte for byte
// the shards' lines; it equals a one-process run except the `time` column. Refuses (IoError naming
// the file) a shard without its sidecar, a shard whose CSV no longer matches its sidecar, a shard
// of other proposals or another configuration, a shard given twice and a missing shard; then
// nothing is written. A DIR stands for every shard (`*.shard.json`) in it.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace ppc {

struct MergeCommandOptions {
  std::string out;                  // merged BOP results CSV
  std::vector<std::string> shards;  // shard CSVs or folders of them
  // UsageError-able (CheckCommandLine): --out and at least one shard are required.
  void Check() const;
};

void SetupMerge(CLI::App& app);

// Checks the shard set, writes `out` atomically, prints a summary line; returns 0.
int RunMerge(const MergeCommandOptions& options);

}  // namespace ppc
