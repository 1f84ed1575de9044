cmake_minimum_required(VERSION 3.25)
project(versor VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the algebra is meant to be measured as users build it.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# The machine's own instruction set (FMA, AVX2/AVX-512 where present); OFF gives portable x86-64.
option(VERSOR_NATIVE "Compile for the building machine's CPU (-march=native)" ON)
option(VERSOR_BUILD_TESTS "Build the tests" ON)
option(VERSOR_BUILD_BENCH "Build the benchmarks" ON)
set(VERSOR_WITHOUT "" CACHE STRING "Parts to leave out of this build (e.g. audio), for working on one part at a time")

add_compile_options(-Wall -Wextra -Werror)
if(VERSOR_NATIVE)
  add_compile_options(-march=native)
endif()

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
add_subdirectory(app)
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
