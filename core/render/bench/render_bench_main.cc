// ppc_render_bench: per-render wall time of the renderer for batches of 1 and 16 requests, at 256x256
// and 640x480, for 5K and 50K triangle meshes (RenderBenchOptions defaults). Example:
//   ppc_render_bench --repeats 7 --phong --all-outputs
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>

#include "core/render/render_bench.h"
#include "core/util/logging.h"
#include "core/util/memory.h"

int main(int argc, char** argv) {
  ppc::InitLogging();
  ppc::KeepFreedMemoryForReuse();
  ppc::RenderBenchOptions options;
  bool require_gpu = false;
  int atlas_max_pixels = ppc::RendererOptions().atlas_max_pixels;
  CLI::App app{"Renderer benchmark: ms per render for batches, image sizes and mesh sizes"};
  app.add_option("--batch-sizes", options.batch_sizes, "requests per RenderBatch call");
  app.add_option("--widths", options.widths, "image widths (paired with --heights)");
  app.add_option("--heights", options.heights, "image heights");
  app.add_option("--triangles", options.triangles, "approximate mesh sizes");
  app.add_option("--repeats", options.repeats, "timed calls per configuration (median reported)");
  app.add_flag("--phong", options.phong, "Phong shading instead of Lambertian");
  app.add_flag("--all-outputs", options.all_outputs, "also read back depth and instance buffers");
  app.add_flag("--require-gpu", require_gpu, "fail if only a software rasteriser is available");
  app.add_option("--atlas-max-pixels", atlas_max_pixels, "RendererOptions::atlas_max_pixels (batch packing)");
  CLI11_PARSE(app, argc, argv);
  try {
    ppc::RendererOptions renderer_options;
    renderer_options.require_gpu = require_gpu;
    renderer_options.atlas_max_pixels = atlas_max_pixels;
    std::cout << ppc::BenchmarkRenderer(options, renderer_options).ToTable();
  } catch (const std::exception& e) {
    std::cerr << "ppc_render_bench: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
