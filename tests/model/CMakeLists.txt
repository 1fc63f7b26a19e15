ppc_add_test(NAME model/critic_test SRCS critic_test.cc LINK_LIBS ppc_model)
ppc_add_test(NAME model/weights_test SRCS weights_test.cc LINK_LIBS ppc_model)
# The converter round trip runs where python3-torch is installed (tools/install_deps.sh --with-python).
execute_process(COMMAND /usr/bin/python3 -c "import torch" RESULT_VARIABLE ppc_python_torch_rc
                OUTPUT_QUIET ERROR_QUIET)
if(ppc_python_torch_rc EQUAL 0)
  target_compile_definitions(model_weights_test PRIVATE PPC_CONVERTER)
endif()
