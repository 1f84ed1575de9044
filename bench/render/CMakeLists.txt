# Benchmarks of render/: frames of 1,000 elements and of 10,000 moving points at 1280×720, offscreen,
# each frame's PNG encoded on the writer's thread; the element layer alone.
if(NOT TARGET versor::render)
  return()
endif()
add_executable(render_bench render_bench.cpp)
find_package(PNG REQUIRED)  # the encoder before libdeflate, compared
target_link_libraries(render_bench PRIVATE versor::render benchmark::benchmark PNG::PNG)
set_target_properties(render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
