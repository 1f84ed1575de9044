add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE versor::engine versor::sim benchmark::benchmark)
set_target_properties(sim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
