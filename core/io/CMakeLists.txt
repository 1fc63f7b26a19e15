ppc_add_library(ppc_io
  SRCS image.cc image_header.cc mesh.cc ply_check.cc object_bundle.cc
       bop/bop_json.cc bop/camera.cc bop/dataset.cc bop/frame_images.cc bop/depth.cc bop/gt_info.cc bop/models_info.cc
       bop/results_csv.cc bop/scene.cc bop/targets.cc bop/object_pool.cc
  PUBLIC_LINK_LIBS ppc_geometry assimp::assimp nlohmann_json::nlohmann_json ppc::hdf5 ppc::opencv)
add_subdirectory(shards)
