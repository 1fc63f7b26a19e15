# The robustness catalogue (issue 15): malformed inputs the tests make themselves, each asserting the
# exit code and the message's key words; and the output-path rules of core/util/fs.h.
add_library(ppc_robustness_support STATIC robustness_support.cc)
target_link_libraries(ppc_robustness_support PUBLIC ppc_test_bop ppc_io ppc_cli)
ppc_set_warnings(ppc_robustness_support)
ppc_add_test(NAME robustness/bop_inputs_test SRCS bop_inputs_test.cc LINK_LIBS ppc_robustness_support LABELS robustness)
ppc_add_test(NAME robustness/file_inputs_test SRCS file_inputs_test.cc
             LINK_LIBS ppc_robustness_support ppc_model ppc_shards ppc_eval_lib ppc_train_lib LABELS robustness)
ppc_add_test(NAME robustness/outputs_test SRCS outputs_test.cc LINK_LIBS ppc_robustness_support ppc_model LABELS robustness)
ppc_add_test(NAME robustness/cli_inputs_test SRCS cli_inputs_test.cc LINK_LIBS ppc_robustness_support LABELS robustness)
set_tests_properties(robustness/cli_inputs_test PROPERTIES TIMEOUT 300)
ppc_add_test(NAME robustness/train_inputs_test SRCS train_inputs_test.cc
             LINK_LIBS ppc_robustness_support ppc_train_lib LABELS robustness)
set_tests_properties(robustness/train_inputs_test PROPERTIES TIMEOUT 300)
