# Tests of the geometry garden and the simulation classes: every *_test.cpp here is one idea.
file(GLOB geo_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(geo_test_sources)
  add_executable(geo_tests ${geo_test_sources})
  # versor_test_support: tests/ga/support.hpp
  target_link_libraries(geo_tests PRIVATE versor::engine versor_test_support GTest::gtest_main)
  target_compile_options(geo_tests PRIVATE -O1)
  gtest_discover_tests(geo_tests DISCOVERY_TIMEOUT 60)
endif()
