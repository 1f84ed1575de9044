# The show offline timed as a user runs it: the `versor render` process on the default piece, 10 s of
# sound, with and without 1280×720 frames at 30 fps and the video (budgets: frames ≤ 60 s, sound ≤ 2 s).
if(NOT TARGET versor OR NOT TARGET versor::render)
  return()
endif()
add_executable(show_bench show_bench.cpp)
target_link_libraries(show_bench PRIVATE benchmark::benchmark)
target_include_directories(show_bench PRIVATE ${PROJECT_SOURCE_DIR}/bench/common)
target_compile_definitions(show_bench PRIVATE VERSOR_EXECUTABLE="$<TARGET_FILE:versor>")
add_dependencies(show_bench versor)
set_target_properties(show_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
