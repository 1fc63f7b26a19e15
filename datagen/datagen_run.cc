#include "datagen/datagen_run.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "core/io/backgrounds.h"
#include "core/io/bop/dataset.h"
#include "core/synth/datagen_options.h"
#include "core/synth/frame_generator.h"
#include "core/synth/shard_plan.h"
#include "core/synth/synth_run.h"
#include "core/util/config.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/logging.h"
#include "core/util/progress.h"
#include "datagen/bop_output.h"
#include "datagen/bop_twin.h"

namespace ppc {
namespace {

void CheckArgs(const DatagenArgs& a) {
  if (a.dataset.empty()) throw UsageError("--dataset is required (a BOP root with models/models_info.json)");
  if (a.out.empty()) throw UsageError("--out is required");
  if (!a.like.empty()) {
    if (a.format != SynthFormat::kBop)
      throw UsageError("--like writes a BOP split: it needs --format bop, got --format " + EnumName(a.format));
    if (!a.obj_ids.empty()) throw UsageError("--like renders the split's own instances: drop --obj");
    if (a.frames != 0 || a.num_shards != 0 || a.shard_index >= 0) {
      throw UsageError(
          "--like renders every image of the split, one scene per source scene: drop --frames, "
          "--num-shards and --shard-index");
    }
    return;
  }
  if (a.obj_ids.empty()) throw UsageError("--obj is required (one or more object ids, e.g. --obj 1,2)");
  if (a.num_shards < 0) throw UsageError("--num-shards must be positive");
  if (a.frames < 0) throw UsageError("--frames must be positive");
}

SynthRunRecord Record(const DatagenArgs& a, const ShardPlan& plan) {
  SynthRunRecord r;
  r.format = a.format;
  r.seed = a.seed;
  r.num_shards = plan.num_shards;
  r.like = a.like;
  r.obj_ids = a.obj_ids;
  return r;
}

std::function<void()> AbortHook() {
  const char* env = std::getenv("PPC_DATAGEN_ABORT_AFTER_FRAMES");
  if (!env) return {};
  const long limit = std::strtol(env, nullptr, 10);
  auto count = std::make_shared<long>(0);
  return [limit, count] {
    if (++*count >= limit) std::_Exit(75);
  };
}

}  // namespace

DatagenSummary Summarise(const OutputStats& stats, const Progress& progress, const std::string& gl_renderer) {
  DatagenSummary summary;
  summary.shards_built = stats.shards_built;
  summary.shards_skipped = stats.shards_skipped;
  summary.frames = stats.frames;
  summary.occluded_frames = stats.occluded_frames;
  summary.seconds = progress.ElapsedSeconds();
  summary.frames_per_s = summary.seconds > 0 ? stats.frames / summary.seconds : 0.0;
  summary.gl_renderer = gl_renderer;
  return summary;
}

// The --like run: the source split read and checked first, then its twin (datagen/bop_twin.h).
DatagenSummary RunLike(const DatagenArgs& args,
                       DatagenOptions options,
                       const BopDataset& dataset,
                       const BackgroundSource& backgrounds) {
  const TwinSource source = ReadTwinSource(args.like, dataset, options.output.depth_scale);
  // The split's camera in resolved_config.yaml (each image is rendered with its own K and size).
  options.camera.width = source.camera.width, options.camera.height = source.camera.height;
  options.camera.fx = source.camera.k.fx, options.camera.fy = source.camera.k.fy;
  options.camera.cx = source.camera.k.cx, options.camera.cy = source.camera.k.cy;
  ShardPlan plan;
  plan.num_shards = static_cast<int>(source.scenes.size());
  options.renderer.max_width = std::max(options.renderer.max_width, source.camera.width);
  options.renderer.max_height = std::max(options.renderer.max_height, source.camera.height);
  for (const TwinScene& scene : source.scenes) {
    plan.frames += static_cast<int>(scene.images.size());
    for (const TwinImage& image : scene.images) {  // the renderer takes the split's largest image
      options.renderer.max_width = std::max(options.renderer.max_width, image.spec.width);
      options.renderer.max_height = std::max(options.renderer.max_height, image.spec.height);
    }
  }
  options.renderer.atlas_max_pixels =
      std::max(options.renderer.atlas_max_pixels, options.renderer.max_width * options.renderer.max_height);
  CheckSplitMadeAlike(args.out, options, Record(args, plan));
  WriteSynthRunFiles(options, Record(args, plan), args.out);
  FrameGenerator generator(options, dataset, {}, backgrounds, true);
  PPC_LOG_INFO(
      "ppc_datagen: GL_RENDERER {}, {}, the Phong twin of {}: {} images in {} scenes, targets {}",
      generator.gl_renderer(), backgrounds.Describe(), source.split_dir, plan.frames, plan.num_shards,
      source.targets_path.empty() ? "= every instance (it has no targets file)" : "from " + source.targets_path);
  OutputContext context;
  context.options = &options;
  context.generator = &generator;
  context.seed = args.seed;
  context.out = args.out;
  Progress progress("datagen frames", plan.frames);
  context.progress = &progress;
  context.on_frame = AbortHook();
  const OutputStats stats = WriteBopTwin(source, context);
  progress.Finish();
  return Summarise(stats, progress, generator.gl_renderer());
}

DatagenSummary RunDatagen(const DatagenArgs& args) {
  CheckArgs(args);
  DatagenOptions options = LoadOptions<DatagenOptions>(args.config, args.overrides);
  if (args.frames > 0) options.output.frames = args.frames;
  const BopDataset dataset(args.dataset);
  const BackgroundSource backgrounds(args.backgrounds, options.output.background_image_set);
  if (!args.like.empty()) return RunLike(args, options, dataset, backgrounds);
  const ShardPlan plan = MakeShardPlan(options.output.frames, options.output.frames_per_shard, args.num_shards);
  if (args.shard_index >= plan.num_shards) {
    throw UsageError("--shard-index " + std::to_string(args.shard_index) + " is out of range: there are " +
                     std::to_string(plan.num_shards) + " shards");
  }
  if (args.format == SynthFormat::kBop) CheckSplitMadeAlike(args.out, options, Record(args, plan));
  SynthRunRecord record = Record(args, plan);
  OutputContext context;
  context.obj_ids = args.obj_ids;
  context.plan = plan;
  for (int s = 0; s < plan.num_shards; ++s) {
    if (args.shard_index < 0 || s == args.shard_index) context.shards.push_back(s);
  }
  context.seed = args.seed;
  context.out = args.out;
  if (args.format == SynthFormat::kHdf5) {
    // Before the run files are replaced: which finished shards are this run's, and none that is not.
    const ShardHashes earlier = AcceptedShardHashes(args.out, options, record);
    record.earlier_shard_hashes.assign(earlier.accepted.begin() + 1, earlier.accepted.end());
    context.config_hash = earlier.accepted.front();
    context.accepted_hashes = earlier.accepted;
    context.earlier_run_changes = earlier.changes;
    CheckFinishedShards(context);
  }
  context.config_hash = WriteSynthRunFiles(options, record, args.out);

  FrameGenerator generator(options, dataset, args.obj_ids, backgrounds, args.format == SynthFormat::kBop);
  PPC_LOG_INFO("ppc_datagen: GL_RENDERER {}, {}, {} frames in {} shards{}", generator.gl_renderer(),
               backgrounds.Describe(), plan.frames, plan.num_shards,
               args.format == SynthFormat::kHdf5 ? " per object" : "");
  context.options = &options;
  context.generator = &generator;
  int64_t total = 0;
  for (int s : context.shards) total += plan.End(s) - plan.Begin(s);
  if (args.format == SynthFormat::kHdf5) total *= static_cast<int64_t>(args.obj_ids.size());
  Progress progress("datagen frames", total);
  context.progress = &progress;
  context.on_frame = AbortHook();
  const OutputStats stats = args.format == SynthFormat::kHdf5 ? WriteHdf5Shards(context) : WriteBopSplit(context);
  progress.Finish();
  return Summarise(stats, progress, generator.gl_renderer());
}

}  // namespace ppc
