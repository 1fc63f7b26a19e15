# Fuzzing (docs/testing.md): the entry points of the readers, one libFuzzer executable per target
# (PPC_FUZZ=ON, clang; tools/fuzz.sh), and the corpus replay test of the normal suite.
ppc_add_library(ppc_fuzz_entries
  SRCS fuzz_entries.cc
  PUBLIC_LINK_LIBS ppc_eval_config ppc_io ppc_util)

if(PPC_BUILD_TESTS)
  ppc_add_executable(ppc_fuzz_replay SRCS corpus_replay.cc LINK_LIBS ppc_fuzz_entries)
  target_compile_definitions(ppc_fuzz_replay PRIVATE PPC_FUZZ_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_test(NAME fuzz/corpus_replay
           COMMAND ppc_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
  # About a second; a past hang coming back fails here instead of at ctest's default timeout.
  ppc_set_test_timeout(fuzz/corpus_replay 120)
endif()

if(PPC_FUZZ)
  set(PPC_FUZZ_TARGETS bop_scene_gt bop_scene_gt_info bop_scene_camera bop_camera bop_models_info
                       bop_targets results_csv ply_mesh yaml_config)
  add_custom_target(ppc_fuzzers)
  foreach(name ${PPC_FUZZ_TARGETS})
    ppc_add_executable(fuzz_${name} SRCS fuzz_main.cc LINK_LIBS ppc_fuzz_entries)
    target_compile_definitions(fuzz_${name} PRIVATE PPC_FUZZ_TARGET="${name}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(ppc_fuzzers fuzz_${name})
  endforeach()
endif()
