# ppc_synth: the synthetic observations ppc_datagen writes and ppc_train generates online: the
# randomisation options, the frame generator (poses, Phong parameters, occluders), the compositor
# (backgrounds, blur, HSV noise), the camera (sensor: optics blur, white balance, noise, tone, JPEG),
# the shard plan and the HDF5 shard writer.
ppc_add_library(ppc_synth
  SRCS datagen_options.cc compositor.cc sensor.cc frame_generator.cc hdf5_output.cc synth_run.cc
  PUBLIC_LINK_LIBS ppc_render ppc_shards ppc_io ppc_util ppc::opencv)
