# audio_bench: offline rendering speed of the audio engine (see the header of audio_bench.cpp).
add_executable(audio_bench audio_bench.cpp)
target_link_libraries(audio_bench PRIVATE versor::audio benchmark::benchmark)
set_target_properties(audio_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
target_compile_definitions(audio_bench PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
