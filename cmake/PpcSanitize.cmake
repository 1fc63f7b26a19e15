# Sanitizer and fuzzing builds (docs/testing.md).
#
# PPC_SANITIZE=address,undefined (any list that -fsanitize= takes) instruments every target of the
# project, compile and link: frame pointers and line tables (-g1) kept for readable stacks, UBSan without recovery so that
# undefined behaviour fails the test that hit it. Third-party libraries (libtorch, OpenCV, Mesa,
# assimp, yaml-cpp, HDF5) are Debian's uninstrumented builds; tools/sanitize.sh runs the suite with
# the options and the suppressions (tools/sanitizers/) that they need.
#
# PPC_FUZZ=ON (clang only) builds the libFuzzer targets of fuzz/ and instruments the project's code
# for them (-fsanitize=fuzzer-no-link,address,undefined); tools/fuzz.sh configures such a build.
set(PPC_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(PPC_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies address,undefined)" OFF)

if(PPC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PPC_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14 "
                        "-DCMAKE_C_COMPILER=clang-14, as tools/fuzz.sh does")
  endif()
  if(PPC_SANITIZE STREQUAL "")
    set(PPC_SANITIZE "address,undefined")
  endif()
  # Coverage instrumentation for every object; the fuzzer executables add -fsanitize=fuzzer
  # (libFuzzer's main) in fuzz/CMakeLists.txt.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(NOT PPC_SANITIZE STREQUAL "")
  add_compile_options(-fsanitize=${PPC_SANITIZE} -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${PPC_SANITIZE})
  if(PPC_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
    add_link_options(-fno-sanitize-recover=undefined)
  endif()
  message(STATUS "ppc: sanitizers: ${PPC_SANITIZE}")
endif()

# Instrumented code runs 2-10x slower (libtorch and Mesa are not instrumented, ppc's loops are):
# tests with a TIMEOUT get PPC_TIMEOUT_SCALE times theirs. ppc_set_test_timeout(TEST SECONDS).
if(PPC_SANITIZE STREQUAL "")
  set(PPC_TIMEOUT_SCALE 1)
else()
  set(PPC_TIMEOUT_SCALE 8)
endif()
function(ppc_set_test_timeout test seconds)
  math(EXPR scaled "${seconds} * ${PPC_TIMEOUT_SCALE}")
  set_tests_properties(${test} PROPERTIES TIMEOUT ${scaled})
endfunction()
