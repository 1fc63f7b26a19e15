// ppc_train --config FILE --dataset DIR --obj ID --shards DIR --out DIR
//           [--real-split NAME --real-list FILE] [--resume] [--validate CRITIC] [--set key.path=value ...]
// ppc_train --config FILE --dataset DIR --objects SPEC --val-objects SPEC --out DIR [--resume] ...
// Trains one critic for one object, or one critic over a pool of objects (train/trainer.h lists
// what lands in OUT/).
#include <CLI/CLI.hpp>

#include <fmt/format.h>
#include <iostream>

#include "core/cli/cli_app.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/logging.h"
#include "core/util/memory.h"
#include "train/stop_signal.h"
#include "train/trainer.h"

int main(int argc, char** argv) {
  ppc::InitLogging();
  ppc::KeepFreedMemoryForReuse();
  CLI::App app{"ppc_train: train a pose proposal critic for one object"};
  ppc::SetupCommonOptions(app, "ppc_train");
  std::string config;
  std::vector<std::string> overrides;
  ppc::TrainPaths paths;
  app.add_option("--config", config, "YAML config (configs/train/*.yaml)")->required();
  app.add_option("--dataset", paths.dataset, "BOP dataset root (models/, models_info.json)")->required();
  app.add_option("--obj", paths.obj_id, "object id (a per-object critic)")->check(ppc::IntInRange(1, 999999));
  app.add_option(
      "--objects", paths.objects,
      "a pool of objects for one critic over all of them: \"1-1150\", \"1,4,7\", \"all\" (online frames only)");
  app.add_option("--val-objects", paths.val_objects, "the pool's validation objects, never trained on");
  app.add_option("--shards", paths.shards, "shard folder (manifest.json) or ppc_datagen --out (with --obj)");
  app.add_option("--out", paths.out, "output folder")->required();
  app.add_option("--real-split", paths.real_split, "real BOP split to mix in (e.g. train)");
  app.add_option("--real-list", paths.real_list, "image list of the real split: 'scene_id im_id' per line");
  app.add_flag("--resume", paths.resume,
               "continue from OUT/checkpoints/last.pt (none: a warning, training from scratch; a changed config: "
               "an error naming the keys)");
  app.add_flag("--resume-changed-config", paths.resume_changed_config,
               "with --resume: continue although the config differs from the checkpoint's (a warning per key)");
  app.add_option("--stop-after-minutes", paths.stop_after_minutes,
                 "stop cleanly after the first epoch ending past this many minutes (continue with --resume)")
      ->check(CLI::NonNegativeNumber);
  std::string validate;
  app.add_option(
      "--validate", validate,
      "score this critic.pt on the config's validation samples (writes OUT/validation.json) instead of training");
  std::string init;
  app.add_option("--init", init,
                 "start from a ppc critic: 'generic' (the shipped object-agnostic critic), a checkpoint or a run "
                 "folder (sets train.init)");
  app.add_option("--set", overrides, "config override key.path=value (repeatable)");
  bool incomplete = false;
  const int rc = ppc::RunApp(app, "ppc_train", argc, argv, [&] {
    if ((paths.obj_id > 0) == paths.is_pool())
      throw ppc::UsageError("give --obj ID (a per-object critic) or --objects SPEC (a pool), not both or neither");
    if (paths.obj_id > 0 && paths.shards.empty()) throw ppc::UsageError("--obj needs --shards DIR");
    if (paths.resume_changed_config && !paths.resume) throw ppc::UsageError("--resume-changed-config needs --resume");
    if (!init.empty()) {  // recorded in resolved_config.yaml; quoted, so any path stays a string
      std::string quoted;
      for (char c : init) quoted += c == '\'' ? std::string("''") : std::string(1, c);
      overrides.push_back("train.init='" + quoted + "'");
    }
    const ppc::TrainOptions options = ppc::LoadOptions<ppc::TrainOptions>(config, overrides);
    if (!validate.empty()) {
      const ppc::Validation v = ppc::ValidateCritic(options, paths, validate);
      const ppc::ValMetrics& m = v.metrics;
      std::string kinds;
      for (const auto& [kind, r] : v.near_by_kind)
        kinds += fmt::format(", {} {:.3f} ({})", ppc::EnumName(kind), r.spearman, r.count);
      std::cout << fmt::format(
                       "ppc_train --validate {}: val MAE {:.2f} px, Spearman {:.3f}, near (<10 px) {:.3f} "
                       "({} of {} samples; by kind{})",
                       v.critic, m.mae_px, m.spearman, m.spearman_near, m.count_near, m.count, kinds)
                << (v.frame.frames > 0
                        ? fmt::format("; within a frame: Spearman {:.3f} ({} frames), near pairs "
                                      "ordered {:.3f} ({})",
                                      v.frame.spearman, v.frame.frames, v.frame.pair_order_near, v.frame.pairs_near)
                        : std::string())
                << std::endl;
      return;
    }
    ppc::InstallStopSignals();  // SIGINT / SIGTERM: stop cleanly after the epoch in progress
    const ppc::TrainSummary summary = ppc::RunTraining(options, paths);
    std::cout << ppc::SummaryLine(summary,
                                  paths.is_pool() ? "pool " + paths.objects : "obj " + std::to_string(paths.obj_id))
              << std::endl;
    incomplete = !summary.completed;
  });
  // A stopped run is no finished critic: a script that goes on with the folder must know it.
  return rc == ppc::kExitSuccess && incomplete ? ppc::kExitIncomplete : rc;
}
