# ppc_datagen: domain-randomised synthetic observations -> HDF5 shards or BOP splits.
ppc_add_library(ppc_datagen_lib
  SRCS datagen_options.cc compositor.cc frame_generator.cc hdf5_output.cc bop_split_files.cc bop_output.cc bop_twin.cc datagen_run.cc
  PUBLIC_LINK_LIBS ppc_render ppc_shards ppc_io ppc_util ppc::opencv
  PRIVATE_LINK_LIBS nlohmann_json::nlohmann_json)
ppc_add_executable(ppc_datagen SRCS main.cc objects_command.cc LINK_LIBS ppc_datagen_lib ppc_objects_montage ppc_cli fmt::fmt)
ppc_add_executable(ppc_datagen_contact_sheet SRCS contact_sheet_main.cc LINK_LIBS ppc_shards ppc_cli)
