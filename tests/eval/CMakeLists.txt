ppc_add_test(NAME eval/refine_command_test SRCS refine_command_test.cc LINK_LIBS ppc_eval_lib)
