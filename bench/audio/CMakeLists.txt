# audio_bench: offline rendering speed of the audio engine (see the header of audio_bench.cpp).
add_executable(audio_bench audio_bench.cpp)
target_link_libraries(audio_bench PRIVATE versor::audio benchmark::benchmark)
set_target_properties(audio_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
target_compile_definitions(audio_bench PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# scsynth_compare: the same scene rendered by SuperCollider's scsynth in NRT mode (SynthDef and score
# written by scsynth_nrt/scsynth_workload), timed against ours; runs only where scsynth is installed.
add_executable(scsynth_compare scsynth_compare.cpp scsynth_nrt.cpp scsynth_workload.cpp)
target_link_libraries(scsynth_compare PRIVATE versor::audio)
set_target_properties(scsynth_compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
