# Benchmarks of osc/: messages decoded, validated and queued per second on one core.
if(NOT TARGET versor_osc)
  return()
endif()
add_executable(osc_bench osc_bench.cpp)
target_link_libraries(osc_bench PRIVATE versor::osc benchmark::benchmark)
target_compile_definitions(osc_bench PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(osc_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
