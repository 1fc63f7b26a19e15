# Tests of ppc_datagen, its shards (core/io/shards) and background sources (core/io/backgrounds).
ppc_add_test(NAME datagen/shards_test SRCS shards_test.cc LINK_LIBS ppc_shards)
ppc_add_test(NAME datagen/backgrounds_test SRCS backgrounds_test.cc LINK_LIBS ppc_shards)
ppc_add_test(NAME datagen/datagen_test SRCS datagen_test.cc datagen_test_support.cc LINK_LIBS ppc_datagen_lib ppc_test_bop)
add_dependencies(datagen_datagen_test ppc_datagen)
ppc_add_test(NAME datagen/bop_split_test SRCS bop_split_test.cc datagen_test_support.cc LINK_LIBS ppc_datagen_lib ppc_test_bop)
ppc_add_test(NAME datagen/bop_twin_test SRCS bop_twin_test.cc datagen_test_support.cc LINK_LIBS ppc_datagen_lib ppc_test_bop)
add_dependencies(datagen_bop_twin_test ppc_datagen)
