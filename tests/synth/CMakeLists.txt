# Tests of core/synth beyond what ppc_datagen's own tests cover: the camera model (sensor).
ppc_add_test(NAME synth/sensor_test SRCS sensor_test.cc LINK_LIBS ppc_synth)
