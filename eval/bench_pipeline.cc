// The render and datagen sections of `ppc_eval bench` (eval/bench_sections.h).
#include <algorithm>
#include <filesystem>

#include "core/io/backgrounds.h"
#include "core/io/bop/dataset.h"
#include "core/render/render_bench.h"
#include "core/synth/frame_generator.h"
#include "core/synth/shard_plan.h"
#include "core/synth/synth_run.h"
#include "core/util/check.h"
#include "core/util/config.h"
#include "core/util/logging.h"
#include "core/util/progress.h"
#include "eval/bench_sections.h"

namespace ppc {

double Median(std::vector<double> values) {
  PPC_CHECK(!values.empty());
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

nlohmann::json BenchRender(BenchContext& ctx) {
  RenderBenchOptions ro;
  ro.batch_sizes = {ctx.options.render_batch};
  ro.widths = {256};
  ro.heights = {256};
  ro.triangles = {5000, 50000};
  ro.repeats = ctx.options.repeats;
  ro.warmup = 1;
  const RenderBenchStats stats = BenchmarkRenderer(ro, ctx.eval.renderer);
  PPC_CHECK_EQ(stats.rows.size(), 2u);
  nlohmann::json j;
  j["render_gl_renderer"] = stats.gl_renderer;
  j["render_batch_size"] = ctx.options.render_batch;
  const char* names[] = {"5k", "50k"};
  for (int i = 0; i < 2; ++i) {
    const RenderBenchRow& r = stats.rows[static_cast<size_t>(i)];
    j[std::string("render_per_s_") + names[i]] = 1000.0 / r.ms_per_render;
    j[std::string("render_ms_") + names[i]] = r.ms_per_render;
    j[std::string("render_cpu_ms_") + names[i]] = r.cpu_ms_per_render;
    j[std::string("render_triangles_") + names[i]] = r.triangles;
  }
  return j;
}

nlohmann::json BenchDatagen(BenchContext& ctx) {
  // ppc_datagen's HDF5 path with its own parts (core/synth): the generator and the shard writer.
  DatagenOptions options = LoadOptions<DatagenOptions>(ctx.options.datagen_config);
  options.output.frames = ctx.options.datagen_frames;
  const std::string out = ctx.scratch + "/datagen";
  std::filesystem::remove_all(out);  // a rerun must generate, not skip finished shards
  const BopDataset dataset(ctx.options.dataset);
  const BackgroundSource backgrounds("", options.output.background_image_set);
  SynthRunRecord record;
  record.obj_ids = {ctx.options.obj_id};
  OutputContext context;
  context.options = &options;
  context.obj_ids = record.obj_ids;
  context.plan = MakeShardPlan(options.output.frames, options.output.frames_per_shard, 0);
  for (int s = 0; s < context.plan.num_shards; ++s) context.shards.push_back(s);
  record.num_shards = context.plan.num_shards;
  context.seed = record.seed;
  context.out = out;
  context.config_hash = WriteSynthRunFiles(options, record, out);
  FrameGenerator generator(options, dataset, record.obj_ids, backgrounds, false);
  context.generator = &generator;
  Progress progress("datagen frames", options.output.frames);
  context.progress = &progress;
  const OutputStats stats = WriteHdf5Shards(context);
  progress.Finish();
  PPC_CHECK_EQ(stats.frames, ctx.options.datagen_frames);
  ctx.shards = out;
  const double seconds = progress.ElapsedSeconds();
  nlohmann::json j;
  j["datagen_frames"] = stats.frames;
  j["datagen_seconds"] = seconds;
  j["datagen_frames_per_s"] = seconds > 0 ? stats.frames / seconds : 0.0;
  j["datagen_ms_per_frame"] = 1000.0 * seconds / static_cast<double>(stats.frames);
  return j;
}

const std::string& EnsureBenchShards(BenchContext& ctx) {
  if (ctx.shards.empty()) {
    PPC_LOG_INFO("bench train: generating {} frames of object {} first", ctx.options.datagen_frames,
                 ctx.options.obj_id);
    BenchDatagen(ctx);
  }
  return ctx.shards;
}

}  // namespace ppc
