// ppc_datagen: domain-randomised synthetic observations (paper appendix) as HDF5 shards or a BOP
// split. Usage (ARCHITECTURE.md):
//   ppc_datagen --config FILE --dataset DIR --obj ID[,ID...] --out DIR [--backgrounds DIR]
//               [--shard-index I --num-shards N] [--format hdf5|bop] [--frames N] [--seed S]
//   ppc_datagen --config FILE --dataset DIR --format bop --like ROOT/SPLIT --out DIR [--seed S]
//   ppc_datagen objects --out DIR [--count N] [--seed S] ...   (datagen/objects_command.h)
//   ppc_datagen objects-montage --models DIR/models --out FILE.png [--obj POOL]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <utility>

#include "core/cli/cli_app.h"
#include "core/util/logging.h"
#include "core/util/memory.h"
#include "datagen/datagen_run.h"
#include "datagen/objects_command.h"

int main(int argc, char** argv) {
  ppc::InitLogging();
  ppc::KeepFreedMemoryForReuse();
  ppc::DatagenArgs args;
  CLI::App app{"ppc_datagen: synthetic training observations (HDF5 shards) or BOP test splits"};
  ppc::SetupCommonOptions(app, "ppc_datagen");
  app.add_option("--config", args.config, "datagen YAML (configs/datagen/*.yaml); required without a subcommand");
  app.add_option("--dataset", args.dataset,
                 "BOP dataset root (models/models_info.json); required without a subcommand");
  app.add_option("--obj", args.obj_ids, "target object id(s), comma separated (required without --like)")
      ->delimiter(',')
      ->check(ppc::IntInRange(1, 999999));
  app.add_option("--like", args.like, "ROOT/SPLIT: render the Phong twin of this BOP split (with --format bop)");
  app.add_option("--out", args.out, "output folder; required without a subcommand");
  app.add_option("--backgrounds", args.backgrounds, "VOCdevkit/VOC2012 root or photo folder (default: procedural)");
  app.add_option("--shard-index", args.shard_index, "build only this shard (array jobs)")
      ->check(ppc::IntInRange(0, 999999));
  app.add_option("--num-shards", args.num_shards, "number of shards (default: frames / output.frames_per_shard)")
      ->check(ppc::IntInRange(1, 999999));
  ppc::AddEnumOption(&app, "--format", &args.format, "hdf5 (training shards) or bop (a BOP split)");
  app.add_option("--frames", args.frames, "frames (per object for hdf5), overrides output.frames")
      ->check(ppc::IntInRange(1, 100000000));
  app.add_option("--seed", args.seed, "base seed")->check(ppc::SeedValue());
  app.add_option("--set", args.overrides, "config override key.path=value (repeatable)");
  ppc::SetupObjectsCommands(app);
  app.require_subcommand(0, 1);
  return ppc::RunApp(app, "ppc_datagen", argc, argv, [&app, &args] {
    if (!app.get_subcommands().empty()) return;  // the subcommand ran in its callback
    for (const auto& [flag, value] :
         {std::pair{"--config", &args.config}, {"--dataset", &args.dataset}, {"--out", &args.out}})
      if (value->empty()) throw ppc::UsageError(std::string(flag) + " is required");
    const ppc::DatagenSummary s = ppc::RunDatagen(args);
    std::printf(
        "ppc_datagen: %lld frames (%lld occluded) in %d shards built, %d already finished; %.1f s, "
        "%.2f frames/s; out %s\n",
        static_cast<long long>(s.frames), static_cast<long long>(s.occluded_frames), s.shards_built, s.shards_skipped,
        s.seconds, s.frames_per_s, args.out.c_str());
  });
}
