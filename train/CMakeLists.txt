# ppc_train: sample sources, proposal sampler, sample builder, threaded batch loader, trainer loop,
# run files (logs, summary, curves) and the thin executable.
ppc_add_library(ppc_train_lib
  SRCS train_options.cc proposal_sampler.cc sample_sources.cc sample_builder.cc batch_loader.cc
       val_metrics.cc curves.cc run_files.cc training_data.cc trainer.cc distributed.cc
  PUBLIC_LINK_LIBS ppc_datagen_lib ppc_refine_critic ppc_model ppc_render ppc_shards ppc_io ppc_geometry ppc_util
  PRIVATE_LINK_LIBS nlohmann_json::nlohmann_json fmt::fmt)
ppc_add_executable(ppc_train SRCS main.cc LINK_LIBS ppc_train_lib ppc_cli)
if(PPC_HAVE_GLOO)
  target_compile_definitions(ppc_train_lib PRIVATE PPC_HAVE_GLOO USE_C10D_GLOO)
  target_include_directories(ppc_train_lib SYSTEM PRIVATE ${PPC_GLOO_INCLUDE_DIR})
endif()
