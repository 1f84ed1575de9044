# A project that takes versor in with FetchContent, as a subproject (docs/building.md, As a subproject):
# configured by ../subproject.cmake with its own CMAKE_CXX_FLAGS_RELEASE and no build type. It checks
# that versor left out its tests, benchmarks and executable, kept the parent's flags and build type, and
# put its warnings on its own targets only; then builds one program on versor::engine.
cmake_minimum_required(VERSION 3.25)
project(versor_parent LANGUAGES CXX)

set(parent_release_flags "${CMAKE_CXX_FLAGS_RELEASE}")
set(parent_build_type "${CMAKE_BUILD_TYPE}")

include(FetchContent)
FetchContent_Declare(versor SOURCE_DIR ${VERSOR_SOURCE})
FetchContent_MakeAvailable(versor)

set(problems)
foreach(target versor ga_tests runtime_tests audio_tests ga_bench versor_scsynth)
  if(TARGET ${target})
    list(APPEND problems "versor added its target ${target}")
  endif()
endforeach()
foreach(target versor::engine versor::sim versor::runtime versor::audio versor::scene)
  if(NOT TARGET ${target})
    list(APPEND problems "versor did not add ${target}")
  endif()
endforeach()
# Seen from here and from versor's own folder (where versor's targets take their flags).
get_directory_property(versor_release_flags DIRECTORY ${versor_SOURCE_DIR} DEFINITION CMAKE_CXX_FLAGS_RELEASE)
get_directory_property(versor_build_type DIRECTORY ${versor_SOURCE_DIR} DEFINITION CMAKE_BUILD_TYPE)
foreach(flags CMAKE_CXX_FLAGS_RELEASE versor_release_flags)
  if(NOT "${${flags}}" STREQUAL parent_release_flags)
    list(APPEND problems "${flags} is '${${flags}}', not the parent's '${parent_release_flags}'")
  endif()
endforeach()
foreach(type CMAKE_BUILD_TYPE versor_build_type)
  if(NOT "${${type}}" STREQUAL parent_build_type)
    list(APPEND problems "${type} is '${${type}}', not the parent's '${parent_build_type}'")
  endif()
endforeach()

add_executable(parent main.cpp)
target_link_libraries(parent PRIVATE versor::engine)

get_directory_property(directory_options COMPILE_OPTIONS)
get_target_property(parent_options parent COMPILE_OPTIONS)
if(directory_options OR parent_options)
  list(APPEND problems "the parent's options are '${directory_options}' '${parent_options}': versor's leaked")
endif()
get_target_property(runtime_options versor_runtime COMPILE_OPTIONS)
if(NOT "-Wall" IN_LIST runtime_options OR "-Werror" IN_LIST runtime_options OR "-march=native" IN_LIST runtime_options)
  list(APPEND problems "versor_runtime's options are '${runtime_options}', not -Wall -Wextra alone")
endif()

if(problems)
  list(JOIN problems "\n  " problems)
  message(FATAL_ERROR "versor as a subproject:\n  ${problems}")
endif()
