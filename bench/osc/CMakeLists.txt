# Benchmarks of osc/: messages decoded, validated and queued per second on one core.
if(NOT TARGET versor_osc)
  return()
endif()
add_executable(osc_bench osc_bench.cpp)
target_link_libraries(osc_bench PRIVATE versor::osc benchmark::benchmark)
# The tests' Session rig (tests/osc/rig.hpp, without GoogleTest).
target_compile_definitions(osc_bench PRIVATE VERSOR_OSC_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/osc")
target_include_directories(osc_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/osc)
set_target_properties(osc_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
add_executable(oscquery_bench oscquery_bench.cpp)
target_link_libraries(oscquery_bench PRIVATE versor::osc benchmark::benchmark)
set_target_properties(oscquery_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
