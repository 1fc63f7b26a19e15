# ppc_shards: HDF5 shards of synthetic training samples (writer, reader, manifest) and background
# image sets for ppc_datagen.
ppc_add_library(ppc_shards
  SRCS hdf5_util.cc shard_writer.cc shard_reader.cc manifest.cc ../backgrounds.cc
  PUBLIC_LINK_LIBS ppc_io ppc_util ppc::hdf5 ppc::opencv
  PRIVATE_LINK_LIBS nlohmann_json::nlohmann_json)
