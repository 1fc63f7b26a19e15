// `ppc_eval blend-critics --in A.pt --in B.pt --weight W --out OUT.pt`: a critic whose weights are
// W * A's + (1 - W) * B's (every parameter and floating buffer; both critics built with the same
// model options and patch geometry), written weights-only with A's epoch, step, configuration and
// contract. With A a per-object fine-tune and B the generic critic it started from, this is the
// weight-space ensemble of Wortsman et al. (WiSE-FT, CVPR 2022): one critic, one forward pass, that
// keeps more of the generic critic's robustness to a change of domain than the fine-tune alone
// (docs/photoreal.md "Blending a fine-tune with the generic critic").
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace ppc {

struct BlendCommandOptions {
  std::vector<std::string> in;  // two critic checkpoints (files; `generic` for the shipped critic)
  double weight = 0.5;          // of the first; the second gets 1 - weight
  std::string out;
  // UsageError-able (CheckCommandLine): two --in, weight in [0, 1], --out differs from both.
  void Check() const;
};

void SetupBlendCritics(CLI::App& app);

// Writes options.out atomically and prints one summary line; returns 0. IoError naming the file
// when an input is missing, corrupt, or does not fit the other (model options, geometry, shapes).
int RunBlendCritics(const BlendCommandOptions& options);

}  // namespace ppc
