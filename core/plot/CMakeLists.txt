# The plotting engine (sweeps, training curves, validation scatter): OpenCV drawing, PNG via core/io.
ppc_add_library(ppc_plot
  SRCS plot.cc
  PUBLIC_LINK_LIBS ppc_io ppc::opencv
  PRIVATE_LINK_LIBS fmt::fmt)
