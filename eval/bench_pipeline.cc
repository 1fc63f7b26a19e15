// The render and datagen sections of `ppc_eval bench` (eval/bench_sections.h).
#include <algorithm>
#include <filesystem>

#include "core/render/render_bench.h"
#include "core/util/check.h"
#include "core/util/logging.h"
#include "datagen/datagen_run.h"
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
  DatagenArgs args;
  args.config = ctx.options.datagen_config;
  args.dataset = ctx.options.dataset;
  args.obj_ids = {ctx.options.obj_id};
  args.out = ctx.scratch + "/datagen";
  args.format = "hdf5";
  args.frames = ctx.options.datagen_frames;
  args.seed = 1;
  std::filesystem::remove_all(args.out);  // a rerun must generate, not skip finished shards
  const DatagenSummary s = RunDatagen(args);
  PPC_CHECK_EQ(s.frames, ctx.options.datagen_frames);
  ctx.shards = args.out;
  nlohmann::json j;
  j["datagen_frames"] = s.frames;
  j["datagen_seconds"] = s.seconds;
  j["datagen_frames_per_s"] = s.frames_per_s;
  j["datagen_ms_per_frame"] = 1000.0 * s.seconds / static_cast<double>(s.frames);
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
