ppc_add_test(NAME util/config_test SRCS config_test.cc LINK_LIBS ppc_util)
ppc_add_test(NAME util/rng_test SRCS rng_test.cc LINK_LIBS ppc_util)
ppc_add_test(NAME util/memory_test SRCS memory_test.cc LINK_LIBS ppc_util)
