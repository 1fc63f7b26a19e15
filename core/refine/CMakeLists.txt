# ppc_refine: the objective J(theta) interface, the oracle, finite differences, optimisers and the
# refiner (paper sec. 3 Part III); no renderer and no torch, so the oracle path builds fast.
ppc_add_library(ppc_refine
  SRCS error_function.cc finite_difference.cc optimizers.cc oracle_error.cc proposal.cc
       refine_options.cc refiner.cc
  PUBLIC_LINK_LIBS ppc_geometry ppc_util)

# ppc_refine_critic: patches (zoom-in + Lambertian render), the learned critic's J(theta) and the
# edge check of refined poses (edge_check.h).
ppc_add_library(ppc_refine_critic
  SRCS patches.cc critic_error.cc edge_check.cc
  PUBLIC_LINK_LIBS ppc_refine ppc_render ppc_io
  PRIVATE_LINK_LIBS ppc_model)
