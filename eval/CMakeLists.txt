# ppc_eval: refine / sweep / bench subcommands (each a SetupX/RunX pair in its own file).
ppc_add_executable(ppc_eval
  SRCS main.cc eval_config.cc eval_objects.cc montage.cc plot.cc refine_command.cc sweep_command.cc
       bench_command.cc perturb_command.cc
  LINK_LIBS ppc_refine_critic ppc_refine ppc_model ppc_render ppc_io CLI11::CLI11 nlohmann_json::nlohmann_json)
