# audio_bench: offline rendering speed of the audio engine (see the header of audio_bench.cpp).
add_executable(audio_bench audio_bench.cpp)
target_link_libraries(audio_bench PRIVATE versor::audio versor::scsynth benchmark::benchmark)
set_target_properties(audio_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
target_compile_definitions(audio_bench PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# scsynth_compare: the same scene rendered by SuperCollider's scsynth in NRT mode (SynthDef and score
# written by versor::scsynth, tools/scsynth), timed against ours; runs only where scsynth is installed.
add_executable(scsynth_compare scsynth_compare.cpp)
target_link_libraries(scsynth_compare PRIVATE versor::audio versor::scsynth)
set_target_properties(scsynth_compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# field_bench: sound fields — rotation and boost matrices, their application, a field streamed from disk.
add_executable(field_bench field_bench.cpp)
target_link_libraries(field_bench PRIVATE versor::audio benchmark::benchmark)
set_target_properties(field_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
