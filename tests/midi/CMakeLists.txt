# Tests of midi/: the decoder on byte sequences, the bindings' values, the patch's [[midi]] table (its
# errors with their places, docs/midi.md's examples), the drain's counts; and, through real MIDI with no
# hardware, RtMidi's JACK back-end on a dummy JACK server that midi_jack.sh starts and stops: the test is
# the controller, sending controllers, notes and bend to our input's port.
if(NOT TARGET versor_midi)
  return()
endif()
file(GLOB midi_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(midi_tests ${midi_test_sources})
target_link_libraries(midi_tests PRIVATE versor::midi GTest::gtest_main)
target_compile_definitions(midi_tests PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERSOR_MIDI_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(midi_tests DISCOVERY_TIMEOUT 60)

# Through JACK: the controller side is an RtMidiOut the test opens (RtMidi's own JACK code); the drain
# runs inside the allocation trap of tests/audio/alloc_hook.cpp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VERSOR_MIDI_TEST_DEPS REQUIRED IMPORTED_TARGET rtmidi)
find_program(VERSOR_JACKD jackd)
add_executable(midi_jack_tests jack/jack_test.cpp ${PROJECT_SOURCE_DIR}/tests/audio/alloc_hook.cpp)
target_link_libraries(midi_jack_tests PRIVATE versor::midi PkgConfig::VERSOR_MIDI_TEST_DEPS GTest::gtest_main)
target_compile_definitions(midi_jack_tests PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERSOR_MIDI_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
if(VERSOR_JACKD)
  add_test(NAME midi.jack COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/midi_jack.sh $<TARGET_FILE:midi_jack_tests>)
  set_tests_properties(midi.jack PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endif()

# `versor run` with MIDI (run_midi.py): the server as a process with --midi-virtual, JACK's own
# jack_midiseq as the controller and jack_midi_dump to read what it sends, curl and python3-liblo as clients.
find_program(VERSOR_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(VERSOR_JACK_MIDISEQ jack_midiseq)
if(VERSOR_JACKD AND VERSOR_JACK_MIDISEQ AND VERSOR_SYSTEM_PYTHON AND TARGET versor)
  add_test(NAME midi.run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/midi_jack.sh ${VERSOR_SYSTEM_PYTHON}
    ${CMAKE_CURRENT_SOURCE_DIR}/run_midi.py $<TARGET_FILE:versor> ${PROJECT_SOURCE_DIR}/tests/osc/patches/tone.toml
    ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(midi.run PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endif()
