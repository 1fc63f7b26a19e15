# Catch2 (v2, Debian's catch2 package) tests mirroring core/ and the executables.
find_package(Catch2 REQUIRED)
add_library(ppc_test_main STATIC support/test_main.cc support/temp_dir.cc support/log_capture.cc)
target_include_directories(ppc_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ppc_test_main PUBLIC Catch2::Catch2 ppc_util Eigen3::Eigen)
# The synthetic BOP datasets of the tests (tests/support/synthetic_bop.h).
add_library(ppc_test_bop STATIC support/synthetic_bop.cc)
target_link_libraries(ppc_test_bop PUBLIC ppc_test_main ppc_io)
ppc_set_warnings(ppc_test_bop)
# Untrained critic checkpoints (tests/support/untrained_critic.h).
add_library(ppc_test_critic STATIC support/untrained_critic.cc)
target_link_libraries(ppc_test_critic PUBLIC ppc_test_main ppc_model)
ppc_set_warnings(ppc_test_critic)
# One object over grey, and a colour cast of it (tests/support/tinted_frame.h).
add_library(ppc_test_frames STATIC support/tinted_frame.cc)
target_link_libraries(ppc_test_frames PUBLIC ppc_test_main ppc_render)
ppc_set_warnings(ppc_test_frames)


add_subdirectory(util)
add_subdirectory(geometry)
foreach(dir io plot render objects model metrics refine synth datagen train eval cli e2e photoreal tools robustness)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
