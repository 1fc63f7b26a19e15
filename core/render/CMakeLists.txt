# ppc_render: headless EGL context + OpenGL renderer (RGB / depth / instance, Lambertian and Phong).
ppc_add_library(ppc_render
  SRCS egl_context.cc gl_objects.cc primitive_meshes.cc projection.cc renderer.cc
  PUBLIC_LINK_LIBS ppc_io ppc_geometry
  PRIVATE_LINK_LIBS PkgConfig::EGL PkgConfig::EPOXY)
