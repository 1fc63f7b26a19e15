# tools/lib_graph.py: the executables' libraries side by side on core (docs/architecture.md).
add_test(NAME tools/lib_graph_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lib_graph_test.sh)
set_tests_properties(tools/lib_graph_test PROPERTIES ENVIRONMENT "PPC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
# tools/check_format.sh: every C++ file as .clang-format says (clang-format from tools/install_deps.sh).
add_test(NAME tools/format_check_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_check_test.sh)
set_tests_properties(tools/format_check_test PROPERTIES ENVIRONMENT "PPC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
# tools/critic_table.sh (issue 13 part 5) on a tiny held-out object-5 set, generic row only.
add_test(NAME tools/critic_table_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/critic_table_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# tools/refine_tune.sh (refinement settings on a tuning split of their own) on 2 frames, generic critic.
add_test(NAME tools/refine_tune_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/refine_tune_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
