# ppc_training: what a critic is trained from and how: the training options, sample sources
# (shards, real BOP frames, online frames), proposal sampler, sample builder, threaded batch loader,
# validation metrics and the loop (TrainStep / TrainEpoch / Evaluate). ppc_train runs it with its
# run files; `ppc_eval bench` times it.
ppc_add_library(ppc_training
  SRCS train_options.cc proposal_sampler.cc sample_sources.cc sample_builder.cc batch_loader.cc
       val_metrics.cc training_data.cc train_loop.cc
  PUBLIC_LINK_LIBS ppc_synth ppc_refine_critic ppc_model ppc_render ppc_shards ppc_io ppc_geometry ppc_util
  PRIVATE_LINK_LIBS fmt::fmt)
