ppc_add_test(NAME metrics/pose_error_test SRCS pose_error_test.cc LINK_LIBS ppc_metrics)
ppc_add_test(NAME metrics/recall_test SRCS recall_test.cc LINK_LIBS ppc_metrics ppc_test_bop)
ppc_add_test(NAME metrics/bop_errors_test SRCS bop_errors_test.cc LINK_LIBS ppc_metrics)
ppc_add_test(NAME metrics/bop_recall_test SRCS bop_recall_test.cc LINK_LIBS ppc_metrics)
