# Tests of the show offline: `versor render` of every example patch and of the default piece (sound,
# frames), picture and sound agreeing frame by frame, spatial balance through each spatialiser,
# byte-identity across a wall-clock second with the video read by ffprobe, a score's pictures, SIGINT
# and SIGTERM leaving valid files, bad input, `versor devices` kept quiet, and `versor run` without a
# patch playing the default piece. All run the executable as a user does, from Debian's system Python
# (standard library only).
if(NOT TARGET versor OR NOT TARGET versor::scene)
  return()
endif()
find_program(VERSOR_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT VERSOR_SYSTEM_PYTHON)
  message(STATUS "tests/show left out: they need /usr/bin/python3")
  return()
endif()
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(work ${CMAKE_CURRENT_BINARY_DIR})
if(TARGET versor::render)
  file(GLOB example_patches CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/patches/*.toml)
  # what these draw moves only from outside (ADM-OSC, a device server) or only in the sound (a sound field)
  set(still_patches adm_objects device_hub sky_boost)
  foreach(patch ${example_patches})
    get_filename_component(name ${patch} NAME_WE)
    set(motion moves)
    if(name IN_LIST still_patches)
      set(motion still)
    endif()
    add_test(NAME show.render.${name} COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/render_example.py
      $<TARGET_FILE:versor> ${patch} ${work} ${motion})
    set_tests_properties(show.render.${name} PROPERTIES TIMEOUT 60)
  endforeach()
  # picture and sound frame by frame: a ball's pixels against the pinhole projection, its balance against
  # stereo's law at the same moment
  add_test(NAME show.agree COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/agree.py $<TARGET_FILE:versor>
    ${here}/patches/sweep.toml ${work})
  set_tests_properties(show.agree PROPERTIES TIMEOUT 60)
  add_test(NAME show.render.embedded COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/render_example.py
    $<TARGET_FILE:versor> default ${work} moves)
  find_program(VERSOR_FFPROBE ffprobe)
  if(VERSOR_FFPROBE)
    add_test(NAME show.identical COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/identical.py $<TARGET_FILE:versor> ${work})
    add_test(NAME show.sigint COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/sigint.py $<TARGET_FILE:versor> ${work})
    set_tests_properties(show.identical show.sigint PROPERTIES TIMEOUT 120)
  endif()
  if(TARGET versor::osc)
    add_test(NAME show.score COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/score.py $<TARGET_FILE:versor> ${work})
    set_tests_properties(show.score PROPERTIES TIMEOUT 60)
  else()
    message(STATUS "show.identical and show.sigint left out: they need ffmpeg's ffprobe")
  endif()
endif()
add_test(NAME show.spatial COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/spatial.py $<TARGET_FILE:versor>
  ${here}/patches/side.toml ${work})
set(parts_built scene)
foreach(part osc render)
  if(TARGET versor::${part})
    string(APPEND parts_built ",${part}")
  endif()
endforeach()
add_test(NAME show.bad_input COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/bad_input.py $<TARGET_FILE:versor> ${here} ${work}
  ${parts_built})
set_tests_properties(show.spatial show.bad_input PROPERTIES TIMEOUT 60)
if(TARGET versor::audio)
  add_test(NAME show.devices COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/devices.py $<TARGET_FILE:versor>)
  set_tests_properties(show.devices PROPERTIES TIMEOUT 60)
  if(TARGET versor::osc)  # versor run --audio device, as quiet
    add_test(NAME show.run_device_quiet COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/run_device_quiet.py
      $<TARGET_FILE:versor> ${here}/patches/side.toml)
    set_tests_properties(show.run_device_quiet PROPERTIES TIMEOUT 60)
  endif()
endif()
if(TARGET versor::osc)
  add_test(NAME show.run_default COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/run_default.py $<TARGET_FILE:versor> ${work})
  set_tests_properties(show.run_default PROPERTIES TIMEOUT 60)
  # --spatialiser over the patch's, live, kept at a reload (a recording read by sox's soxi)
  find_program(VERSOR_SOXI soxi)
  if(VERSOR_SOXI)
    add_test(NAME show.run_spatialiser COMMAND ${VERSOR_SYSTEM_PYTHON} ${here}/run_spatialiser.py $<TARGET_FILE:versor>
      ${here}/patches/side.toml ${work})
    set_tests_properties(show.run_spatialiser PROPERTIES TIMEOUT 60)
  endif()
endif()
