# ppc_objects: seeded procedural objects (shape families, colour patterns, symmetries) written as a
# BOP models/ folder (issue 13, docs/objects.md). ppc_objects_montage renders a grid of them.
ppc_add_library(ppc_objects
  SRCS mesh_builder.cc shapes.cc measure.cc symmetry.cc colors.cc families_solid.cc families_parts.cc generator.cc
  PUBLIC_LINK_LIBS ppc_io ppc_util nlohmann_json::nlohmann_json
  PRIVATE_LINK_LIBS fmt::fmt)
ppc_add_library(ppc_objects_montage
  SRCS montage.cc
  PUBLIC_LINK_LIBS ppc_objects ppc_render ppc::opencv)
