ppc_add_library(ppc_io
  SRCS image.cc mesh.cc
  PUBLIC_LINK_LIBS ppc_geometry assimp::assimp nlohmann_json::nlohmann_json ppc::hdf5 ppc::opencv)
