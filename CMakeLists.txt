cmake_minimum_required(VERSION 3.16)
project(ppc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PPC_BUILD_TESTS "Build the Catch2 test suite" ON)
option(PPC_WERROR "Treat warnings as errors" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PpcHelpers)
include(PpcDependencies)
include(PpcSanitize)

enable_testing()

add_subdirectory(core)
add_subdirectory(datagen)
add_subdirectory(train)
add_subdirectory(eval)
add_subdirectory(fuzz)
if(PPC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
