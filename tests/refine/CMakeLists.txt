ppc_add_test(NAME refine/finite_difference_test SRCS finite_difference_test.cc LINK_LIBS ppc_refine)
ppc_add_test(NAME refine/proposal_test SRCS proposal_test.cc LINK_LIBS ppc_refine)
ppc_add_test(NAME refine/refiner_test SRCS refiner_test.cc refine_fixtures.cc LINK_LIBS ppc_refine)
ppc_add_test(NAME refine/critic_error_test SRCS critic_error_test.cc LINK_LIBS ppc_refine_critic ppc_model ppc_render)
