# ppc_refine: the objective J(theta), finite differences, optimisers, the refiner (paper sec. 3 III).
ppc_add_library(ppc_refine
  SRCS error_function.cc finite_difference.cc optimizers.cc oracle_error.cc proposal.cc
       refine_options.cc refiner.cc
  PUBLIC_LINK_LIBS ppc_geometry ppc_util)
