# The whole pipeline through the real executables (tests/e2e/pipeline_test.sh).
add_test(NAME e2e/pipeline_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e/pipeline_test PROPERTIES TIMEOUT 300)
