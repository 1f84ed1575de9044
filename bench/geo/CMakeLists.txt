add_executable(geo_bench geo_bench.cpp)
target_link_libraries(geo_bench PRIVATE versor::engine benchmark::benchmark)
set_target_properties(geo_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
