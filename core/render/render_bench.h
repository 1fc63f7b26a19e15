// Renderer benchmark: wall time per render for batches of requests, over image sizes and mesh sizes
// (geodesic spheres filling about 80 % of the image's short side, like a zoom-in patch, random
// rotations). Used by ppc_render_bench (core/render/bench/) and, later, `ppc_eval bench`.
#pragma once

#include <string>
#include <vector>

#include "core/render/renderer.h"

namespace ppc {

struct RenderBenchOptions {
  std::vector<int> batch_sizes = {1, 16};  // requests per RenderBatch call
  std::vector<int> widths = {256, 640};    // image sizes, paired with heights
  std::vector<int> heights = {256, 480};
  std::vector<int> triangles = {5000, 50000};  // approximate mesh sizes (20 f^2 faces, f rounded)
  int repeats = 5;                             // timed RenderBatch calls per configuration (median)
  int warmup = 1;                              // untimed calls first
  bool phong = false;                          // Phong instead of Lambertian shading
  bool all_outputs = false;                    // also depth and instance buffers (else RGB only)
  uint64_t seed = 1;                           // poses
  void Check() const;
  template <class V>
  void VisitFields(V& v) {
    v("batch_sizes", batch_sizes);
    v("widths", widths);
    v("heights", heights);
    v("triangles", triangles);
    v("repeats", repeats);
    v("warmup", warmup);
    v("phong", phong);
    v("all_outputs", all_outputs);
    v("seed", seed);
  }
};

// One configuration's timings.
struct RenderBenchRow {
  int triangles = 0, width = 0, height = 0, batch_size = 0;
  double ms_per_batch = 0.0;       // median wall time of one RenderBatch call, ms
  double ms_per_render = 0.0;      // ms_per_batch / batch_size
  double cpu_ms_per_render = 0.0;  // median process CPU time (all threads) of a call / batch_size, ms
};

struct RenderBenchStats {
  std::string gl_renderer;
  std::vector<RenderBenchRow> rows;
  // A fixed-width text table, one row per configuration, with a header line naming the renderer.
  std::string ToTable() const;
};

// Runs every (triangles, size, batch) configuration on one Renderer made with `renderer_options`.
RenderBenchStats BenchmarkRenderer(const RenderBenchOptions& options, const RendererOptions& renderer_options = {});

}  // namespace ppc
