ppc_add_library(ppc_geometry
  SRCS intrinsics.cc patch_geometry.cc pose_params.cc reprojection.cc rigid3.cc so3.cc symmetry.cc zoom_in.cc
  PUBLIC_LINK_LIBS ppc_util Eigen3::Eigen ppc::opencv)
