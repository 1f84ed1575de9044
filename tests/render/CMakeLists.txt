# Tests of render/: the element layer against the garden (no GL), and offscreen pictures (EGL): each
# element's pixels against an independent projection, dashes, the camera's motion, byte-identical frames.
if(NOT TARGET versor::render)
  return()
endif()
file(GLOB render_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT TARGET versor::scene)
  list(FILTER render_test_sources EXCLUDE REGEX "(still|scene_field)_test.cpp$")
endif()
add_executable(render_tests ${render_test_sources})
target_link_libraries(render_tests PRIVATE versor::render GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)
# The window's tests need a display: under Xvfb when it is installed (llvmpipe over GLX).
find_program(VERSOR_XVFB_RUN xvfb-run)
if(VERSOR_XVFB_RUN)
  add_test(NAME render.window_under_xvfb
           COMMAND ${VERSOR_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:render_tests> --gtest_filter=Window.*)
  set_tests_properties(render.window_under_xvfb PROPERTIES TIMEOUT 120)
  # `versor run` with its window, as a process: read back by ffmpeg's x11grab, driven by oscsend, stopped by
  # SIGTERM (tests/render/live_window.py)
  find_program(VERSOR_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(VERSOR_FFMPEG ffmpeg)
  find_program(VERSOR_OSCSEND oscsend)
  if(TARGET versor AND TARGET versor::osc AND TARGET versor::scene AND VERSOR_SYSTEM_PYTHON AND VERSOR_FFMPEG AND
     VERSOR_OSCSEND)
    add_test(NAME render.live_window_under_xvfb
             COMMAND ${VERSOR_XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${VERSOR_SYSTEM_PYTHON}
                     ${CMAKE_CURRENT_SOURCE_DIR}/live_window.py $<TARGET_FILE:versor>
                     ${CMAKE_CURRENT_SOURCE_DIR}/patches/dot.toml)
    set_tests_properties(render.live_window_under_xvfb PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
  endif()
endif()
