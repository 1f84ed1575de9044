# Tests of audio/. audio_tests links the allocation hook (alloc_hook.cpp): any malloc/free/new/delete
# inside an audio callback aborts, so every test here also checks the real-time rule.
add_executable(audio_tests
  alloc_hook.cpp
  dsp_test.cpp spatial_test.cpp engine_test.cpp layout_test.cpp binaural_test.cpp recorder_test.cpp
  directivity_test.cpp scsynth_test.cpp offline_test.cpp retarded_test.cpp fade_test.cpp files_test.cpp
  field_test.cpp field_engine_test.cpp grouped_test.cpp isa_test.cpp)
# FFTW in double precision is the tests' own spectrum analyser (spectrum.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(VERSOR_TEST_FFTW REQUIRED IMPORTED_TARGET fftw3)
# versor::scsynth: the scsynth comparison's SynthDef/score writer, tested here against scsynth itself.
target_link_libraries(audio_tests PRIVATE versor::audio versor::scsynth GTest::gtest_main PkgConfig::VERSOR_TEST_FFTW)
target_compile_definitions(audio_tests PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               VERSOR_AUDIO_RENDER="$<TARGET_FILE:audio_render>")
add_dependencies(audio_tests audio_render)
gtest_discover_tests(audio_tests DISCOVERY_TIMEOUT 60)

# One fixed scene through every spatialiser into every format: run twice by offline_test.cpp.
add_executable(audio_render render_main.cpp)
target_link_libraries(audio_render PRIVATE versor::audio)
target_compile_definitions(audio_render PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A consumer of the Release library built with and without NDEBUG: public headers must not change
# layout with build flags (consumer_main.cpp).
foreach(variant ndebug debug)
  add_executable(audio_consumer_${variant} consumer_main.cpp)
  target_link_libraries(audio_consumer_${variant} PRIVATE versor::audio)
  add_test(NAME audio.consumer_${variant} COMMAND audio_consumer_${variant})
endforeach()
target_compile_options(audio_consumer_ndebug PRIVATE -DNDEBUG)
target_compile_definitions(audio_consumer_ndebug PRIVATE VERSOR_EXPECT_NDEBUG=1)
target_compile_options(audio_consumer_debug PRIVATE -UNDEBUG)
target_compile_definitions(audio_consumer_debug PRIVATE VERSOR_EXPECT_NDEBUG=0)

# The live path against jackd's dummy back-end (started by the script; 60 s of 256 HOA-3 voices: docs/audio.md, The live test).
add_executable(audio_live live_main.cpp alloc_hook.cpp)
target_link_libraries(audio_live PRIVATE versor::audio)
add_test(NAME audio.live_jack COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_jack.sh $<TARGET_FILE:audio_live> 60)
set_tests_properties(audio.live_jack PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)

# Every public header compiles on its own: one translation unit per header.
file(GLOB audio_public_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/audio/include/versor/audio/*.hpp)
set(audio_header_units)
foreach(h ${audio_public_headers})
  get_filename_component(name ${h} NAME_WE)
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/header_check/${name}.cpp)
  file(CONFIGURE OUTPUT ${unit} CONTENT "#include <versor/audio/${name}.hpp>\n")
  list(APPEND audio_header_units ${unit})
endforeach()
add_library(audio_header_check OBJECT ${audio_header_units})
target_link_libraries(audio_header_check PRIVATE versor::audio)
target_compile_options(audio_header_check PRIVATE -O0)

# The per-instruction-set objects define nothing outside their own namespace (isa_symbols.py says why).
add_test(NAME audio.isa_symbols
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/isa_symbols.py
                 "avx512=$<JOIN:$<TARGET_OBJECTS:versor_audio_avx512>,:>"
                 "avx2=$<JOIN:$<TARGET_OBJECTS:versor_audio_avx2>,:>"
                 "scalar=$<JOIN:$<TARGET_OBJECTS:versor_audio_scalar>,:>")
