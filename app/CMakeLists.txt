# The `versor` executable. Sub-commands: tour (the algebra tour of thesis sections 2–3); eval and table
# (only when the run-time layer is built: VERSOR_WITHOUT=runtime leaves them out); devices (only when the
# audio part is built: VERSOR_WITHOUT=audio leaves it out). A left-out sub-command, asked for, says so.
find_package(CLI11 CONFIG REQUIRED)
add_executable(versor src/main.cpp src/tour.cpp)
target_link_libraries(versor PRIVATE versor::engine CLI11::CLI11)
if(TARGET versor::runtime)
  target_sources(versor PRIVATE src/eval.cpp src/table.cpp)
  target_link_libraries(versor PRIVATE versor::runtime)
  target_compile_definitions(versor PRIVATE VERSOR_HAVE_RUNTIME=1)
endif()
if(TARGET versor::audio)
  target_sources(versor PRIVATE src/devices.cpp src/quiet_stderr.cpp)
  target_link_libraries(versor PRIVATE versor::audio)
  target_compile_definitions(versor PRIVATE VERSOR_HAVE_AUDIO=1)
endif()
# `versor devices` lists the MIDI ports too when midi/ is built
if(TARGET versor::midi)
  target_link_libraries(versor PRIVATE versor::midi)
  target_compile_definitions(versor PRIVATE VERSOR_HAVE_MIDI=1)
endif()

if(TARGET versor::scene)
  # the default piece, patches/default.toml, embedded as a string (regenerated when the patch changes)
  file(READ ${PROJECT_SOURCE_DIR}/patches/default.toml VERSOR_DEFAULT_PIECE)
  configure_file(src/default_piece_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_piece_text.cpp @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/patches/default.toml)
  target_sources(versor PRIVATE src/patch_commands.cpp src/render_command.cpp src/render_progress.cpp
    src/default_piece.cpp ${CMAKE_CURRENT_BINARY_DIR}/default_piece_text.cpp)
  target_sources(versor PRIVATE src/spatialiser_option.cpp)  # --spatialiser of render and run
  # vbap:LAYOUT's stock layouts (patches/layouts), from the source tree until installed
  target_compile_definitions(versor PRIVATE VERSOR_LAYOUT_DIR="${PROJECT_SOURCE_DIR}/patches/layouts")
  if(VERSOR_INSTALL)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/patches/layouts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/versor/layouts)
  endif()
  target_include_directories(versor PRIVATE src)
  target_link_libraries(versor PRIVATE versor::scene)
  target_compile_definitions(versor PRIVATE VERSOR_HAVE_SCENE=1)
endif()
# `versor render --still`: the picture (render/), when it is built with the Scene.
if(TARGET versor::render AND TARGET versor::scene)
  target_sources(versor PRIVATE src/still.cpp src/render_frames.cpp src/render_video.cpp)
  target_link_libraries(versor PRIVATE versor::render)
  target_compile_definitions(versor PRIVATE VERSOR_HAVE_RENDER=1)
endif()

if(TARGET versor::osc)
  target_sources(versor PRIVATE src/run.cpp src/clocked_audio.cpp)
  target_link_libraries(versor PRIVATE versor::osc)
  target_compile_definitions(versor PRIVATE VERSOR_HAVE_OSC=1)
  # `versor run`'s MIDI input (docs/midi.md), when midi/ is built
  if(TARGET versor::midi)
    target_sources(versor PRIVATE src/midi_control.cpp)
    target_link_libraries(versor PRIVATE versor::midi)
    target_compile_definitions(versor PRIVATE VERSOR_HAVE_MIDI=1)
  endif()
  # `versor run`'s window, when the picture is built
  if(TARGET versor::render AND TARGET versor::scene)
    target_sources(versor PRIVATE src/live_window.cpp)
  endif()
endif()

# the browser surface's files (web/), served by `versor run` as they are: from the source tree until installed
if(TARGET versor::osc)
  target_compile_definitions(versor PRIVATE VERSOR_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
  if(VERSOR_INSTALL)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/versor/web)
  endif()
endif()

versor_install(versor versor)

if(VERSOR_BUILD_TESTS)
  # This directory is added before the top level's enable_testing(): enable it here, or ctest never
  # sees the tests below.
  enable_testing()
  # The tour checks each example against its analytic value and exits 1 if one disagrees.
  add_test(NAME app.tour COMMAND versor tour)
  if(TARGET versor::audio)
    # The device list is printed (ALSA's null device at least, or none) and the exit code is 0.
    add_test(NAME app.devices COMMAND versor devices)
  endif()
  if(NOT TARGET versor::runtime)
    # Without the run-time layer, `versor eval` says it is not in this build and exits 1.
    add_test(NAME app.eval_absent COMMAND versor eval "1 + 1")
    set_tests_properties(app.eval_absent PROPERTIES PASS_REGULAR_EXPRESSION
      "'versor eval' is not in this build: it was configured with VERSOR_WITHOUT=runtime")
  endif()
endif()
