# ppc_train: a training run (core/training) with its files: logs, summary, curves, checkpoints,
# and the thin executable.
ppc_add_library(ppc_train_lib
  SRCS curves.cc distributed.cc resume_check.cc run_files.cc stop_signal.cc trainer.cc
  PUBLIC_LINK_LIBS ppc_training ppc_model ppc_util
  PRIVATE_LINK_LIBS ppc_plot nlohmann_json::nlohmann_json fmt::fmt)
ppc_add_executable(ppc_train SRCS main.cc LINK_LIBS ppc_train_lib ppc_cli)
if(PPC_HAVE_GLOO)
  target_compile_definitions(ppc_train_lib PRIVATE PPC_HAVE_GLOO USE_C10D_GLOO)
  target_include_directories(ppc_train_lib SYSTEM PRIVATE ${PPC_GLOO_INCLUDE_DIR})
endif()
