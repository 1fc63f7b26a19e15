# ppc_cli: the command-line conventions the executables share (docs/cli.md): --version, defaults in
# --help, exit codes 0 / 1 / 2. The git describe of the tree is regenerated at every build.
set(ppc_version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/ppc_git_version.h)
add_custom_target(ppc_git_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${ppc_version_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/PpcVersion.cmake
  BYPRODUCTS ${ppc_version_header}
  COMMENT "ppc: git describe -> ppc_git_version.h"
  VERBATIM)
ppc_add_library(ppc_cli
  SRCS cli_app.cc version.cc
  PUBLIC_LINK_LIBS ppc_util CLI11::CLI11
  PRIVATE_LINK_LIBS ppc_render ppc::opencv fmt::fmt)
add_dependencies(ppc_cli ppc_git_version)
target_include_directories(ppc_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# torch/version.h only (TORCH_VERSION): the headers, not the libraries.
target_include_directories(ppc_cli SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
