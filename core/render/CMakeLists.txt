# ppc_render: headless EGL context + OpenGL renderer (RGB / depth / instance, Lambertian and Phong),
# procedural meshes and the renderer benchmark (ppc_render_bench, core/render/bench/).
ppc_add_library(ppc_render
  SRCS egl_context.cc gl_objects.cc primitive_meshes.cc projection.cc render_bench.cc renderer.cc
  PUBLIC_LINK_LIBS ppc_io ppc_geometry
  PRIVATE_LINK_LIBS PkgConfig::EGL PkgConfig::EPOXY fmt::fmt)
ppc_add_executable(ppc_render_bench SRCS bench/render_bench_main.cc LINK_LIBS ppc_render CLI11::CLI11)
