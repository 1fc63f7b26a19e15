ppc_add_test(NAME render/projection_test SRCS projection_test.cc LINK_LIBS ppc_render)
ppc_add_test(NAME render/renderer_test SRCS renderer_test.cc render_test_util.cc LINK_LIBS ppc_render)
ppc_add_test(NAME render/renderer_batch_test SRCS renderer_batch_test.cc render_test_util.cc LINK_LIBS ppc_render)
