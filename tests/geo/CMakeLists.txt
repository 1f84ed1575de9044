# Tests of the geometry garden and the simulation classes: every *_test.cpp here is one idea.
file(GLOB geo_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(geo_test_sources)
  add_executable(geo_tests ${geo_test_sources})
  target_link_libraries(geo_tests PRIVATE versor::engine GTest::gtest_main)
  target_include_directories(geo_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/ga)
  target_compile_options(geo_tests PRIVATE -O1)
  gtest_discover_tests(geo_tests DISCOVERY_TIMEOUT 60)
endif()
