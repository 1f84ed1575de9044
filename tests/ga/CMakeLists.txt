# Tests of the algebra: each file one idea; reference_pairs_N split the all-pairs comparison.
add_executable(ga_tests
  cayley_test.cpp conformal_test.cpp result_types_test.cpp layout_test.cpp laws_test.cpp inverse_test.cpp
  sandwich_test.cpp algebras_test.cpp reference_selftest.cpp batch_isa_test.cpp
  reference_pairs_1.cpp reference_pairs_2.cpp reference_pairs_3.cpp reference_pairs_4.cpp
  reference_pairs_5.cpp reference_pairs_6.cpp reference_pairs_7.cpp)
target_link_libraries(ga_tests PRIVATE versor::engine versor::ga_reference versor::ga_batch GTest::gtest_main)
# Correctness does not need -O3; -O1 keeps the many instantiations quick to build.
target_compile_options(ga_tests PRIVATE -O1)
gtest_discover_tests(ga_tests DISCOVERY_TIMEOUT 60)
# VERSOR_ISA chooses the batch transform's path: the choice test once more with each forced path.
foreach(isa scalar avx2)
  add_test(NAME BatchIsa.ForcedBy_VERSOR_ISA_${isa} COMMAND ga_tests --gtest_filter=BatchIsa.EnvironmentChoosesThePath)
  set_tests_properties(BatchIsa.ForcedBy_VERSOR_ISA_${isa} PROPERTIES ENVIRONMENT VERSOR_ISA=${isa})
endforeach()

add_executable(ga_debug_tests debug_checks_test.cpp)
target_link_libraries(ga_debug_tests PRIVATE versor::engine GTest::gtest_main)
gtest_discover_tests(ga_debug_tests DISCOVERY_TIMEOUT 60)

# Programs that must not compile, each with the message it must give. The compiler sees what a consumer
# of versor::engine sees: C++20 and the include folders of the target (a response file, one per line).
set(compile_fail_flags ${CMAKE_CURRENT_BINARY_DIR}/compile_fail_flags.rsp)
file(GENERATE OUTPUT ${compile_fail_flags}
  CONTENT "-std=c++20\n-I$<JOIN:$<TARGET_PROPERTY:versor_engine,INTERFACE_INCLUDE_DIRECTORIES>,\n-I>\n")
file(GLOB compile_fail_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
foreach(src ${compile_fail_sources})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME compile_fail.${name}
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DFLAGS=@${compile_fail_flags}
      -DSRC=${src} -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/check.cmake)
endforeach()

# The same sandwich tests built for baseline x86-64 (no AVX), so the scalar forms of the vectorised
# paths are exercised too.
add_executable(ga_portable_tests sandwich_test.cpp)
target_link_libraries(ga_portable_tests PRIVATE versor::engine versor::ga_reference GTest::gtest_main)
# (after VERSOR_NATIVE's -march=native, which cmake/build_options.cmake puts first, so this one wins)
target_compile_options(ga_portable_tests PRIVATE -O1 -march=x86-64 -mtune=generic)
gtest_discover_tests(ga_portable_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX portable.)
