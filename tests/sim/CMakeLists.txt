# Tests of the simulation classes (engine/sim): every *_test.cpp here is one idea.
file(GLOB sim_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(sim_tests ${sim_test_sources})
# versor_test_support: tests/ga/support.hpp and tests/geo/euclid.hpp, the plain-vector truth
target_link_libraries(sim_tests PRIVATE versor::engine versor::sim versor_test_support GTest::gtest_main)
# Correctness does not need -O3; -O1 keeps the build quick.
target_compile_options(sim_tests PRIVATE -O1)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
