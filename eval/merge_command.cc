#include "eval/merge_command.h"

#include <fmt/format.h>

#include <iostream>

#include "core/cli/cli_app.h"
#include "core/util/check.h"
#include "core/util/fs.h"
#include "eval/refine_shards.h"

namespace ppc {

void MergeCommandOptions::Check() const {
  PPC_CHECK_MSG(!out.empty(), "--out is required");
  PPC_CHECK_MSG(!shards.empty(), "at least one SHARD.csv is required");
}

int RunMerge(const MergeCommandOptions& options) {
  options.Check();
  const ShardSet shards = CheckShardSet(options.shards);
  const std::string text = MergeShardCsvs(shards);
  std::ostream& summary = SummaryStream({options.out});
  WriteOutput(options.out, text);
  const ShardManifest& m = shards.manifests.front();
  summary << fmt::format("ppc_eval merge: {} rows from {} shards of {} -> {}", m.proposals_rows, shards.csvs.size(),
                         m.proposals, options.out)
          << std::endl;
  return 0;
}

void SetupMerge(CLI::App& app) {
  auto opt = std::make_shared<MergeCommandOptions>();
  CLI::App* sub = app.add_subcommand("merge", "join the shard CSVs of `refine --num-shards` into one results CSV");
  sub->add_option("--out", opt->out, "merged BOP results CSV (- : standard output)")->required();
  sub->add_option("shards", opt->shards, "shard CSVs (each with its .shard.json) or folders of them")->required();
  sub->callback([opt]() {
    CheckCommandLine(*opt);
    RunMerge(*opt);
  });
}

}  // namespace ppc
