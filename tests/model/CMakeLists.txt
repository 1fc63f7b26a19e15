ppc_add_test(NAME model/critic_test SRCS critic_test.cc LINK_LIBS ppc_model)
ppc_add_test(NAME model/weights_test SRCS weights_test.cc LINK_LIBS ppc_model)
ppc_add_test(NAME model/checkpoint_compat_test SRCS checkpoint_compat_test.cc LINK_LIBS ppc_model)
ppc_add_test(NAME model/critic_files_test SRCS critic_files_test.cc LINK_LIBS ppc_model)
