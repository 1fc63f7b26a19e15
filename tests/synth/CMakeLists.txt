# Tests of core/synth beyond what ppc_datagen's own tests cover: the camera model (sensor), the
# frame generator's failure contract.
ppc_add_test(NAME synth/sensor_test SRCS sensor_test.cc LINK_LIBS ppc_synth)
ppc_add_test(NAME synth/frame_generator_test SRCS frame_generator_test.cc ${PROJECT_SOURCE_DIR}/tests/datagen/datagen_test_support.cc
             LINK_LIBS ppc_synth ppc_test_bop)
