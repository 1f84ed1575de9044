# Tests of osc/: the decoder and its corpus of bad packets, the address space (and docs/osc.md against
# it), the dispatcher's validation and replies, timetags landing on their exact sample offline, the
# session's commands, scores; and the server driven as a process by clients no one here wrote (liblo's oscsend
# and oscdump, Python's liblo module), end to end and under a flood.
if(NOT TARGET versor_osc)
  return()
endif()
find_package(nlohmann_json 3 REQUIRED CONFIG)
file(GLOB osc_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(osc_tests ${osc_test_sources})
target_link_libraries(osc_tests PRIVATE versor::osc GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(osc_tests PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERSOR_OSC_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(osc_tests DISCOVERY_TIMEOUT 60)

# The server as a process: Debian's system Python has the liblo module (python3-liblo), and liblo-tools
# gives oscsend and oscdump.
find_program(VERSOR_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(VERSOR_OSCSEND oscsend)
find_program(VERSOR_OSCDUMP oscdump)
if(VERSOR_SYSTEM_PYTHON AND VERSOR_OSCSEND AND VERSOR_OSCDUMP)
  foreach(t end_to_end flood score_live adm_out devices transport)
    add_test(NAME osc.${t} COMMAND ${VERSOR_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py $<TARGET_FILE:versor>
      ${CMAKE_CURRENT_SOURCE_DIR}/patches/tone.toml ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(osc.${t} PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
  endforeach()
  # a stock TouchOSC layout through patches/touch_surface.toml's [[osc.bind]] table
  add_test(NAME osc.touch_bind COMMAND ${VERSOR_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/touch_bind.py
    $<TARGET_FILE:versor> ${PROJECT_SOURCE_DIR}/patches/touch_surface.toml ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(osc.touch_bind PROPERTIES TIMEOUT 60)
  # mDNS: avahi-daemon on a D-Bus of the test's own, avahi-browse as the peer (avahi-daemon, avahi-utils)
  find_program(VERSOR_AVAHI_DAEMON avahi-daemon PATHS /usr/sbin /sbin)
  find_program(VERSOR_AVAHI_BROWSE avahi-browse)
  find_program(VERSOR_DBUS_DAEMON dbus-daemon)
  if(VERSOR_AVAHI_DAEMON AND VERSOR_AVAHI_BROWSE AND VERSOR_DBUS_DAEMON)
    add_test(NAME osc.mdns COMMAND ${VERSOR_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mdns.py $<TARGET_FILE:versor>
      ${CMAKE_CURRENT_SOURCE_DIR}/patches/tone.toml ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(osc.mdns PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
  else()
    message(STATUS "osc.mdns left out: it needs avahi-daemon, avahi-utils and dbus-daemon")
  endif()
  # OSCQuery read by curl and Debian's python3-websockets (the Makefile's packages)
  find_program(VERSOR_CURL curl)
  execute_process(COMMAND ${VERSOR_SYSTEM_PYTHON} -c "import websockets" RESULT_VARIABLE versor_no_websockets
    OUTPUT_QUIET ERROR_QUIET)
  if(VERSOR_CURL AND versor_no_websockets EQUAL 0)
    add_test(NAME osc.oscquery_end_to_end COMMAND ${VERSOR_SYSTEM_PYTHON}
      ${CMAKE_CURRENT_SOURCE_DIR}/oscquery_end_to_end.py $<TARGET_FILE:versor>
      ${CMAKE_CURRENT_SOURCE_DIR}/patches/tone.toml ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(osc.oscquery_end_to_end PROPERTIES TIMEOUT 120)
  else()
    message(STATUS "osc.oscquery_end_to_end left out: it needs curl and python3-websockets")
  endif()
endif()

# The libFuzzer targets of the decoder and of the dispatcher, only with clang (not part of the default build;
# the library's sources compiled again with clang, instrumented, and linked with the system's liblo):
#   cmake --build <dir> --target osc_fuzz
#   <dir>/tests/osc/osc_fuzz_packet -max_total_time=60 <corpus> tests/osc/bad_packets
#   <dir>/tests/osc/osc_fuzz_dispatch -max_total_time=60 <corpus> tests/osc/bad_packets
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
  # The dispatcher's target: the osc sources on the way in compiled with clang, instrumented; the rest (the
  # Scene, the audio engine, the run-time layer) the libraries of this build, as GCC made them.
  set(osc_fuzz_dispatch_objects)
  foreach(src ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_dispatch.cpp packet clock commands dispatcher space session adm devices
      score transport)
    if(NOT IS_ABSOLUTE ${src})
      set(src ${PROJECT_SOURCE_DIR}/osc/src/${src}.cpp)
    endif()
    get_filename_component(name ${src} NAME_WE)
    set(obj ${CMAKE_CURRENT_BINARY_DIR}/fuzz_objects/dispatch_${name}.o)
    add_custom_command(OUTPUT ${obj}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/fuzz_objects
      COMMAND ${VERSOR_CLANGXX} ${osc_fuzz_flags} -march=native -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1
        -DVERSOR_OSC_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
        "-I$<JOIN:$<TARGET_PROPERTY:versor_osc,INCLUDE_DIRECTORIES>,;-I>"
        "-I$<JOIN:$<TARGET_PROPERTY:versor_scene,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
        "-I$<JOIN:$<TARGET_PROPERTY:versor_runtime,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
        "-I$<JOIN:$<TARGET_PROPERTY:versor_audio,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
        "-I$<JOIN:$<TARGET_PROPERTY:versor_sim,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
        -MD -MF ${obj}.d -c ${src} -o ${obj}
      DEPENDS ${src} DEPFILE ${obj}.d COMMAND_EXPAND_LISTS VERBATIM)
    list(APPEND osc_fuzz_dispatch_objects ${obj})
  endforeach()
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/osc_fuzz_dispatch
    COMMAND ${VERSOR_CLANGXX} -fsanitize=fuzzer,address,undefined ${osc_fuzz_dispatch_objects}
      $<TARGET_FILE:versor_osc> $<TARGET_FILE:versor_scene> $<TARGET_FILE:versor_runtime> $<TARGET_FILE:versor_sim>
      $<TARGET_FILE:versor_audio> $<TARGET_FILE:versor_ga_batch> -lsleef -ltomlplusplus -lsndfile -lfftw3f -lmysofa -lportaudio -lasound -llo
      -lavahi-client -lavahi-common -lpthread -lm -o ${CMAKE_CURRENT_BINARY_DIR}/osc_fuzz_dispatch
    DEPENDS ${osc_fuzz_dispatch_objects} versor_osc versor_scene versor_runtime versor_sim versor_audio versor_ga_batch
    COMMENT "Linking the libFuzzer target osc_fuzz_dispatch (clang++-14)" VERBATIM)
  add_custom_target(osc_fuzz DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/osc_fuzz_packet
    ${CMAKE_CURRENT_BINARY_DIR}/osc_fuzz_dispatch)
endif()
