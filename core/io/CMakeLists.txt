ppc_add_library(ppc_io
  SRCS image.cc mesh.cc
       bop/bop_json.cc bop/dataset.cc bop/depth.cc bop/models_info.cc bop/results_csv.cc bop/scene.cc bop/targets.cc
  PUBLIC_LINK_LIBS ppc_geometry assimp::assimp nlohmann_json::nlohmann_json ppc::hdf5 ppc::opencv)
# BOP's annotation rules (calc_gt_info) and the dataset camera.
target_sources(ppc_io PRIVATE bop/camera.cc bop/gt_info.cc)
add_subdirectory(shards)
