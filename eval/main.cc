// ppc_eval: refine pose proposals with a trained critic (or the oracle), plot error sweeps, and
// benchmark the refinement. Each subcommand lives in its own file as a SetupX(CLI::App&) / RunX pair.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <exception>
#include <iostream>

#include "core/util/logging.h"
#include "eval/bench_command.h"
#include "eval/perturb_command.h"
#include "eval/refine_command.h"
#include "eval/score_command.h"
#include "eval/sweep_command.h"

int main(int argc, char** argv) {
  ppc::InitLogging();
  CLI::App app{"ppc_eval: pose refinement with the pose proposal critic (Brynte & Kahl)"};
  app.require_subcommand(1);
  ppc::SetupRefine(app);
  ppc::SetupSweep(app);
  ppc::SetupBench(app);
  ppc::SetupPerturb(app);
  ppc::SetupScore(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "ppc_eval: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
