ppc_add_library(ppc_util
  SRCS check.cc config.cc fs.cc logging.cc memory.cc printable.cc progress.cc rng.cc
  PUBLIC_LINK_LIBS yaml-cpp spdlog::spdlog fmt::fmt Threads::Threads)
