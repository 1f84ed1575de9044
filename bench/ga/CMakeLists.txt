add_executable(ga_bench ga_bench.cpp)
target_link_libraries(ga_bench PRIVATE versor::engine versor::ga_reference benchmark::benchmark)
set_target_properties(ga_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
