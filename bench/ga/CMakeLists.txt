# The straight-line scalar baselines, written at build time from the reference model (baseline_gen.cpp).
add_executable(ga_baseline_gen baseline_gen.cpp)
target_link_libraries(ga_baseline_gen PRIVATE versor::ga_reference)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/baselines.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ga_baseline_gen > ${CMAKE_CURRENT_BINARY_DIR}/generated/baselines.hpp
  DEPENDS ga_baseline_gen
  COMMENT "Writing the straight-line baselines of the hot products")

add_executable(ga_bench ga_bench.cpp shapes_bench.cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/baselines.hpp)
target_include_directories(ga_bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ga_bench PRIVATE versor::engine versor::ga_reference versor::ga_batch benchmark::benchmark)
set_target_properties(ga_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
