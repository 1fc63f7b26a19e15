# core/objects: the procedural objects (families, colours, symmetries, the models/ folder, montage).
ppc_add_test(NAME objects/generator_test SRCS generator_test.cc object_checks.cc LINK_LIBS ppc_objects)
ppc_add_test(NAME objects/symmetry_test SRCS symmetry_test.cc object_checks.cc LINK_LIBS ppc_objects ppc_objects_montage)
set_tests_properties(objects/generator_test objects/symmetry_test PROPERTIES TIMEOUT 300)
