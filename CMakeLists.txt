cmake_minimum_required(VERSION 3.25)

# Release when no build type is given, because the algebra is meant to be measured as users build it
# (CMake's Release flags for GCC and Clang: -O3 -DNDEBUG). Set before project() and only when the
# variable is not defined at all, so a type given on the command line, in the environment or by a
# parent project (which has defined it, empty or not) is never overwritten.
if(NOT DEFINED CMAKE_BUILD_TYPE AND NOT DEFINED ENV{CMAKE_BUILD_TYPE})
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release unless given)")
endif()

project(versor VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

# The options, each with its default and the reason for it, are in docs/building.md.
option(VERSOR_WERROR "Treat compiler warnings as errors (the developer build and CI turn it on)" OFF)
# The machine's own instruction set (FMA, AVX2/AVX-512 where present); OFF gives portable x86-64.
option(VERSOR_NATIVE "Compile for the building machine's CPU (-march=native)" OFF)
# Tests, benchmarks, the executable and the install rules are the top-level project's: a project that
# adds this one with add_subdirectory or FetchContent gets the libraries only, unless it asks.
option(VERSOR_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(VERSOR_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(VERSOR_BUILD_APP "Build the versor executable" ${PROJECT_IS_TOP_LEVEL})
option(VERSOR_INSTALL "Add the install rules and the exported package (cmake --install)" ${PROJECT_IS_TOP_LEVEL})
set(VERSOR_WITHOUT "" CACHE STRING "Parts to leave out of this build (e.g. audio), for working on one part at a time")
if(VERSOR_BUILD_TESTS AND NOT VERSOR_BUILD_APP)
  message(FATAL_ERROR "VERSOR_BUILD_TESTS=ON needs VERSOR_BUILD_APP=ON: the command-line tests "
                      "(app.*, tests/runtime/cli_test.cpp) run the versor executable")
endif()

include(cmake/build_options.cmake)
include(cmake/install.cmake)

add_subdirectory(engine)
# The server's parts, each present once its work has landed.
foreach(part audio osc render midi)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT part IN_LIST VERSOR_WITHOUT)
    add_subdirectory(${part})
  endif()
endforeach()
# The Scene joins the engine and the sound: present when both are.
if(TARGET versor_audio AND TARGET versor_runtime AND NOT scene IN_LIST VERSOR_WITHOUT)
  add_subdirectory(engine/scene)
endif()
if(VERSOR_BUILD_APP)
  add_subdirectory(app)
endif()
# The scsynth writer and the benchmark's scene: a library of the audio part's tests and benchmarks.
if(TARGET versor::audio AND (VERSOR_BUILD_TESTS OR VERSOR_BUILD_BENCH))
  add_subdirectory(tools/scsynth)
endif()

if(VERSOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VERSOR_BUILD_BENCH)
  add_subdirectory(bench)
endif()

versor_apply_build_options(${CMAKE_CURRENT_SOURCE_DIR})
versor_install_package()
