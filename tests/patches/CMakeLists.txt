# The example patches of patches/ as the live session takes them (their [osc] tables, ADM-OSC objects,
# navigation, the touch surface's layout in docs/osc.md); links the control surface.
if(NOT TARGET versor_osc)
  return()
endif()
add_executable(patches_tests patches_test.cpp)
target_link_libraries(patches_tests PRIVATE versor::osc GTest::gtest_main)
target_compile_definitions(patches_tests PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERSOR_OSC_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/osc")
gtest_discover_tests(patches_tests DISCOVERY_TIMEOUT 60)
