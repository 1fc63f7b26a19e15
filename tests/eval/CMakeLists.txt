ppc_add_test(NAME eval/refine_command_test SRCS refine_command_test.cc LINK_LIBS ppc_eval_lib)
ppc_add_test(NAME eval/score_check_test SRCS score_check_test.cc LINK_LIBS ppc_eval_score)
ppc_add_test(NAME eval/bench_command_test SRCS bench_command_test.cc LINK_LIBS ppc_eval_bench)
ppc_add_test(NAME eval/score_bop_check_test SRCS score_bop_check_test.cc LINK_LIBS ppc_eval_score)
