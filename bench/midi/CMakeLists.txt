# Benchmarks of midi/: the decoder on its port's thread, and the render thread's drain (a fed port, the
# same path as RtMidi's callback) with its bindings.
if(NOT TARGET versor_midi)
  return()
endif()
add_executable(midi_bench midi_bench.cpp)
target_link_libraries(midi_bench PRIVATE versor::midi benchmark::benchmark)
set_target_properties(midi_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
