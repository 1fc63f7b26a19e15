// `ppc_eval bench [--config FILE] [--critic CHECKPOINT | --backbone B --input-size S --width W
// --fc-hidden H] [--mesh FILE] [--instances N] [--iterations N] [--sections refine,...] --json FILE`:
// timing figures of the pipeline. Section "refine": the wall time of one refinement iteration
// (all stencils of `instances` objects: one render batch + one forward pass) and of the critic's
// forward pass on the same batch, their ratio, and the share of the iteration outside the forward
// pass. Without --critic a randomly initialised critic of the given architecture is timed (timing
// does not depend on the weights). Sections are registered in bench_command.cc (BenchSections()):
// add one function per section.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace ppc {

struct BenchCommandOptions {
  std::string config;
  std::vector<std::string> overrides;
  std::string critic;                // checkpoint; empty: random critic of the options below
  std::string backbone = "flownets";
  int input_size = 128;              // CPU profile
  double width = 0.5;
  int fc_hidden = 256;
  std::string mesh;                  // empty: a 5120-face geodesic sphere of 100 mm diameter
  int instances = 1;                 // objects refined jointly
  int iterations = 10;
  int repeats = 3;                   // forward-pass timings averaged
  std::vector<std::string> sections = {"refine"};
  std::string json;
  void Check() const;
};

void SetupBench(CLI::App& app);
int RunBench(const BenchCommandOptions& options);

}  // namespace ppc
