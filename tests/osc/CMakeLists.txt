# Tests of osc/: the decoder and its corpus of bad packets, the address space (and docs/osc.md against
# it), the dispatcher's validation and replies, timetags landing on their exact sample offline, the
# session's commands; and the server driven as a process by clients no one here wrote (liblo's oscsend
# and oscdump, Python's liblo module), end to end and under a flood.
if(NOT TARGET versor_osc)
  return()
endif()
file(GLOB osc_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(osc_tests ${osc_test_sources})
target_link_libraries(osc_tests PRIVATE versor::osc GTest::gtest_main)
target_compile_definitions(osc_tests PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERSOR_OSC_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(osc_tests DISCOVERY_TIMEOUT 60)

# The server as a process: Debian's system Python has the liblo module (python3-liblo), and liblo-tools
# gives oscsend and oscdump.
find_program(VERSOR_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(VERSOR_OSCSEND oscsend)
find_program(VERSOR_OSCDUMP oscdump)
if(VERSOR_SYSTEM_PYTHON AND VERSOR_OSCSEND AND VERSOR_OSCDUMP)
  foreach(t end_to_end flood)
    add_test(NAME osc.${t} COMMAND ${VERSOR_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py $<TARGET_FILE:versor>
      ${CMAKE_CURRENT_SOURCE_DIR}/patches/tone.toml ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(osc.${t} PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
  endforeach()
endif()

# The libFuzzer target of the decoder and dispatcher, only with clang (not part of the default build; the
# library's decoding sources compiled again with clang, instrumented, and linked with the system's liblo):
#   cmake --build <dir> --target osc_fuzz
#   <dir>/tests/osc/osc_fuzz_packet -max_total_time=60 <corpus> tests/osc/bad_packets
find_program(VERSOR_CLANGXX NAMES clang++-14)
if(VERSOR_CLANGXX)
  set(osc_fuzz_flags -std=c++20 -O1 -g -fsanitize=fuzzer-no-link,address,undefined
    -I${PROJECT_SOURCE_DIR}/osc/include)
  set(osc_fuzz_objects)
  foreach(src ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_packet.cpp ${PROJECT_SOURCE_DIR}/osc/src/packet.cpp)
    get_filename_component(name ${src} NAME_WE)
    set(obj ${CMAKE_CURRENT_BINARY_DIR}/fuzz_objects/${name}.o)
    add_custom_command(OUTPUT ${obj}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/fuzz_objects
      COMMAND ${VERSOR_CLANGXX} ${osc_fuzz_flags} -MD -MF ${obj}.d -c ${src} -o ${obj}
      DEPENDS ${src} DEPFILE ${obj}.d VERBATIM)
    list(APPEND osc_fuzz_objects ${obj})
  endforeach()
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/osc_fuzz_packet
    COMMAND ${VERSOR_CLANGXX} -fsanitize=fuzzer,address,undefined ${osc_fuzz_objects} -llo
      -o ${CMAKE_CURRENT_BINARY_DIR}/osc_fuzz_packet
    DEPENDS ${osc_fuzz_objects}
    COMMENT "Linking the libFuzzer target osc_fuzz_packet (clang++-14)" VERBATIM)
  add_custom_target(osc_fuzz DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/osc_fuzz_packet)
endif()
