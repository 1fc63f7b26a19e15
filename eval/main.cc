// ppc_eval: refine pose proposals with a trained critic (or the oracle), plot error sweeps, and
// benchmark the refinement. Each subcommand lives in its own file as a SetupX(CLI::App&) / RunX pair.
#include <CLI/CLI.hpp>

#include "core/cli/cli_app.h"
#include "core/util/logging.h"
#include "core/util/memory.h"
#include "eval/bench_command.h"
#include "eval/blend_command.h"
#include "eval/merge_command.h"
#include "eval/perturb_command.h"
#include "eval/refine_command.h"
#include "eval/score_command.h"
#include "eval/sweep_command.h"
#include "eval/upgrade_command.h"

int main(int argc, char** argv) {
  ppc::InitLogging();
  ppc::KeepFreedMemoryForReuse();
  CLI::App app{"ppc_eval: pose refinement with the pose proposal critic (Brynte & Kahl)"};
  ppc::SetupCommonOptions(app, "ppc_eval");
  app.require_subcommand(1);
  ppc::SetupRefine(app);
  ppc::SetupSweep(app);
  ppc::SetupBench(app);
  ppc::SetupPerturb(app);
  ppc::SetupScore(app);
  ppc::SetupMerge(app);
  ppc::SetupUpgradeCritic(app);
  ppc::SetupBlendCritics(app);
  return ppc::RunApp(app, "ppc_eval", argc, argv);
}
