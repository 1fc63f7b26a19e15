ppc_add_test(NAME geometry/so3_test SRCS so3_test.cc LINK_LIBS ppc_geometry)
ppc_add_test(NAME geometry/zoom_in_test SRCS zoom_in_test.cc LINK_LIBS ppc_geometry)
ppc_add_test(NAME geometry/pose_params_test SRCS pose_params_test.cc LINK_LIBS ppc_geometry)
