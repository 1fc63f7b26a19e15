# The shared command-line conventions (core/cli) and the three executables against them.
ppc_add_test(NAME cli/cli_app_test SRCS cli_app_test.cc LINK_LIBS ppc_cli)
add_test(NAME cli/executables_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/executables_test.sh ${PROJECT_BINARY_DIR})
