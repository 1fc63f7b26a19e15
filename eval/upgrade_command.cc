#include "eval/upgrade_command.h"

#include <fmt/format.h>

#include <iostream>
#include <optional>

#include "core/cli/cli_app.h"
#include "core/model/checkpoint.h"
#include "core/util/check.h"

namespace ppc {

void UpgradeCommandOptions::Check() const {
  PPC_CHECK_MSG(!in.empty(), "--in is required");
  PPC_CHECK_MSG(!out.empty(), "--out is required");
  PPC_CHECK_MSG(in != out, "--out must differ from --in (the old checkpoint is kept)");
  PPC_CHECK_GE(zoom_scale, 0.0);
  PPC_CHECK_GE(reference_size, 0);
}

int RunUpgradeCritic(const UpgradeCommandOptions& options) {
  options.Check();
  const CriticContract c = UpgradeCheckpoint(
      options.in, options.out, options.zoom_scale > 0 ? std::optional<double>(options.zoom_scale) : std::nullopt,
      options.reference_size > 0 ? std::optional<int>(options.reference_size) : std::nullopt);
  std::cout << fmt::format(
                   "ppc_eval upgrade-critic: {} -> {}: zoom scale {}, reference patch {} px, input {} px, "
                   "render {} px x{}",
                   options.in, options.out, c.patch.zoom_scale, c.patch.reference_size, c.patch.input_size,
                   c.patch.render_size, c.patch.render_supersample)
            << std::endl;
  return 0;
}

void SetupUpgradeCritic(CLI::App& app) {
  auto opt = std::make_shared<UpgradeCommandOptions>();
  CLI::App* sub = app.add_subcommand("upgrade-critic", "add the patch geometry record to an older critic.pt");
  sub->add_option("--in", opt->in, "critic checkpoint without the record")->required();
  sub->add_option("--out", opt->out, "upgraded checkpoint")->required();
  sub->add_option("--zoom-scale", opt->zoom_scale, "zoom scale it was trained with (0: its config's)");
  sub->add_option("--reference-size", opt->reference_size, "reference patch it was trained with, px (0: its config's)");
  sub->callback([opt]() {
    CheckCommandLine(*opt);
    RunUpgradeCritic(*opt);
  });
}

}  // namespace ppc
