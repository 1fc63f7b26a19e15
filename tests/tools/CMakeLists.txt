# tools/lib_graph.py: the executables' libraries side by side on core (docs/architecture.md).
add_test(NAME tools/lib_graph_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lib_graph_test.sh)
set_tests_properties(tools/lib_graph_test PROPERTIES ENVIRONMENT "PPC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
# tools/check_format.sh: every C++ file as .clang-format says (clang-format from tools/install_deps.sh).
add_test(NAME tools/format_check_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_check_test.sh)
set_tests_properties(tools/format_check_test PROPERTIES ENVIRONMENT "PPC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
