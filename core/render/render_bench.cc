#include "core/render/render_bench.h"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "core/geometry/so3.h"
#include "core/render/primitive_meshes.h"
#include "core/util/check.h"
#include "core/util/rng.h"

namespace ppc {
namespace {

// A request showing the sphere (radius 50 mm at 500 mm) over ~80 % of the short side.
RenderRequest MakeBenchRequest(const RenderBenchOptions& o, int mesh_id, int width, int height, Rng& rng) {
  RenderRequest r;
  r.width = width;
  r.height = height;
  const double f = 0.8 * std::min(width, height) * 500.0 / 100.0;
  r.k = Intrinsics{f, f, (width - 1) / 2.0, (height - 1) / 2.0};
  r.items = {{mesh_id, Rigid3d(RandomRotation(rng), Eigen::Vector3d(0, 0, 500)), 1}};
  r.shading = o.phong ? Shading::kPhong : Shading::kLambertian;
  r.phong.light_in_cam = Eigen::Vector3f(200, -200, 0);
  r.want_rgb = true;
  r.want_depth = r.want_instance = o.all_outputs;
  return r;
}

// CPU time of the whole process (all llvmpipe threads), ms: less sensitive than wall time to other
// processes sharing the cores.
double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double MedianMs(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  return n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
}

}  // namespace

void RenderBenchOptions::Check() const {
  PPC_CHECK(!batch_sizes.empty());
  PPC_CHECK_EQ(widths.size(), heights.size());
  PPC_CHECK(!widths.empty());
  PPC_CHECK(!triangles.empty());
  for (int b : batch_sizes) PPC_CHECK_GE(b, 1);
  for (int t : triangles) PPC_CHECK_GE(t, 20);
  PPC_CHECK_GE(repeats, 1);
  PPC_CHECK_GE(warmup, 0);
}

std::string RenderBenchStats::ToTable() const {
  std::string out = fmt::format("GL_RENDERER: {}\n{:>9} {:>9} {:>6} {:>12} {:>13} {:>17}\n", gl_renderer, "triangles",
                                "size", "batch", "ms/batch", "ms/render", "cpu ms/render");
  for (const RenderBenchRow& r : rows)
    out += fmt::format("{:>9} {:>9} {:>6} {:>12.2f} {:>13.2f} {:>17.2f}\n", r.triangles,
                       fmt::format("{}x{}", r.width, r.height), r.batch_size, r.ms_per_batch, r.ms_per_render,
                       r.cpu_ms_per_render);
  return out;
}

RenderBenchStats BenchmarkRenderer(const RenderBenchOptions& options, const RendererOptions& renderer_options) {
  options.Check();
  RendererOptions ro = renderer_options;  // sized to the largest image asked for
  ro.max_width = *std::max_element(options.widths.begin(), options.widths.end());
  ro.max_height = *std::max_element(options.heights.begin(), options.heights.end());
  ro.atlas_max_pixels = std::max<int64_t>(ro.atlas_max_pixels, int64_t(ro.max_width) * ro.max_height);
  Renderer renderer(ro);
  RenderBenchStats stats;
  stats.gl_renderer = renderer.gl_renderer();
  Rng rng(options.seed);
  for (const int triangles : options.triangles) {
    const int frequency = std::max(1, static_cast<int>(std::lround(std::sqrt(triangles / 20.0))));
    const Mesh mesh = MakeGeodesicSphere(frequency, 50.0, Eigen::Vector3f(-1, -1, -1));
    const int mesh_id = renderer.AddMesh(mesh);
    for (size_t s = 0; s < options.widths.size(); ++s)
      for (const int batch : options.batch_sizes) {
        std::vector<RenderRequest> requests;
        for (int i = 0; i < batch; ++i)
          requests.push_back(MakeBenchRequest(options, mesh_id, options.widths[s], options.heights[s], rng));
        for (int i = 0; i < options.warmup; ++i) renderer.RenderBatch(requests);
        std::vector<double> ms, cpu_ms;
        for (int i = 0; i < options.repeats; ++i) {
          const auto start = std::chrono::steady_clock::now();
          const double cpu_start = ProcessCpuMs();
          const std::vector<RenderOutput> out = renderer.RenderBatch(requests);
          cpu_ms.push_back(ProcessCpuMs() - cpu_start);
          ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
          PPC_CHECK_EQ(out.size(), requests.size());
        }
        RenderBenchRow row;
        row.triangles = mesh.NumFaces();
        row.width = options.widths[s];
        row.height = options.heights[s];
        row.batch_size = batch;
        row.ms_per_batch = MedianMs(ms);
        row.ms_per_render = row.ms_per_batch / batch;
        row.cpu_ms_per_render = MedianMs(cpu_ms) / batch;
        stats.rows.push_back(row);
      }
  }
  return stats;
}

}  // namespace ppc
