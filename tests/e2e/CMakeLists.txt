# The whole pipeline through the real executables (tests/e2e/pipeline_test.sh).
add_test(NAME e2e/pipeline_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
ppc_set_test_timeout(e2e/pipeline_test 300)
# The Slurm scripts (tools/slurm/) on a one-node cluster started on this machine; needs root and
# installs slurm-wlm + munge when missing (docs/scaling.md). tools/test.sh leaves it out unless
# PPC_TEST_SLURM=1: slurmd needs /sys/fs/cgroup mounted, which a bare chroot does not have.
add_test(NAME e2e/slurm_selftest
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/slurm_selftest.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e/slurm_selftest PROPERTIES TIMEOUT 600 LABELS slurm RUN_SERIAL TRUE)
