// `ppc_eval upgrade-critic --in OLD.pt --out NEW.pt [--zoom-scale Z] [--reference-size N]`: rewrites
// a critic.pt written before checkpoints carried the critic's patch geometry
// (core/geometry/patch_geometry.h) with that record, taken from its config_yaml or from the flags
// (which replace the config's). The weights, epoch, step and configuration are copied unchanged.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace ppc {

struct UpgradeCommandOptions {
  std::string in, out;
  double zoom_scale = 0;   // > 0: the critic's zoom scale (else its config's sample.zoom_scale)
  int reference_size = 0;  // > 0: its reference patch (else its config's sample.reference_patch)
  // UsageError-able (CheckCommandLine): --in and --out are required and differ.
  void Check() const;
};

void SetupUpgradeCritic(CLI::App& app);

// Writes options.out atomically and prints the contract written; returns 0.
int RunUpgradeCritic(const UpgradeCommandOptions& options);

}  // namespace ppc
