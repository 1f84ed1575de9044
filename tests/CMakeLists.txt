find_package(GTest REQUIRED)
include(GoogleTest)

# The test helpers shared across parts: tests/ga/support.hpp (tolerances, random elements, the
# comparisons) and tests/geo/euclid.hpp with conversions.hpp (the plain-vector truth).
add_library(versor_test_support INTERFACE)
target_include_directories(versor_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/ga ${CMAKE_CURRENT_SOURCE_DIR}/geo)

foreach(part ga geo sim runtime audio scene osc render midi show patches soak docs install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT part IN_LIST VERSOR_WITHOUT)
    add_subdirectory(${part})
  endif()
endforeach()
# the browser surface's tests (web/ is static files, not a part: tests/web needs osc/)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/web/CMakeLists.txt)
  add_subdirectory(web)
endif()

# `make deps`' table is shell: a quote out of place there stops `make test` before anything is built, so
# its dry run (which reads every row, installs nothing) is a test of its own.
add_test(NAME build.deps_dry_run COMMAND ${PROJECT_SOURCE_DIR}/tools/deps.sh --dry-run --without "${VERSOR_WITHOUT}")
set_tests_properties(build.deps_dry_run PROPERTIES PASS_REGULAR_EXPRESSION "make deps: (the [0-9]+ packages this build needs are installed|installing )")
