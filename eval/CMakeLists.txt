# ppc_eval: refine / sweep / bench / perturb subcommands (each a SetupX/RunX pair in its own file),
# in a library so tests/eval can call the Run functions; main.cc only dispatches.
# Sharded refinement's sidecars and `merge` (docs/scaling.md): torch-free, used by refine and score.
ppc_add_library(ppc_eval_shards
  SRCS refine_shards.cc merge_command.cc
  PUBLIC_LINK_LIBS ppc_io ppc_cli CLI11::CLI11
  PRIVATE_LINK_LIBS fmt::fmt nlohmann_json::nlohmann_json)
# The configuration of ppc_eval (configs/eval/*.yaml): torch-free, so the fuzzers read it as is.
ppc_add_library(ppc_eval_config
  SRCS eval_config.cc
  PUBLIC_LINK_LIBS ppc_refine ppc_render ppc_util)
ppc_add_library(ppc_eval_lib
  SRCS eval_objects.cc montage.cc refine_checks.cc refine_command.cc refine_rows.cc sweep_command.cc
       perturb_command.cc upgrade_command.cc blend_command.cc
  PUBLIC_LINK_LIBS ppc_eval_config ppc_eval_shards ppc_plot ppc_refine_critic ppc_refine ppc_model ppc_render ppc_io ppc_cli CLI11::CLI11
                   nlohmann_json::nlohmann_json)
# `score` (IO engineer) is its own torch-free library so its tests need no libtorch; VSD's depth
# renders use the EGL renderer.
ppc_add_library(ppc_eval_score
  SRCS score_command.cc score_depth.cc
  PUBLIC_LINK_LIBS ppc_eval_shards ppc_metrics ppc_render ppc_io ppc_cli CLI11::CLI11
  PRIVATE_LINK_LIBS fmt::fmt)
# `bench` (BENCH engineer) times every stage with the core libraries the executables use
# (core/synth for datagen, core/training for the training loop); it links no other executable's.
ppc_add_library(ppc_eval_bench
  SRCS bench_command.cc bench_pipeline.cc bench_model.cc bench_refine.cc bench_score.cc
  PUBLIC_LINK_LIBS ppc_eval_lib ppc_training ppc_synth ppc_metrics CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE_LINK_LIBS fmt::fmt)
ppc_add_executable(ppc_eval SRCS main.cc LINK_LIBS ppc_eval_bench ppc_eval_lib ppc_eval_score ppc_cli)
