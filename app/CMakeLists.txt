# The `versor` executable. Sub-commands so far: tour (the algebra tour of thesis sections 2–3), eval and
# table (the run-time algebra: the expression language and the finite-state-machine tables), devices.
find_package(CLI11 CONFIG REQUIRED)
add_executable(versor src/main.cpp src/tour.cpp src/eval.cpp src/table.cpp src/devices.cpp)
target_link_libraries(versor PRIVATE versor::engine versor::runtime versor::audio CLI11::CLI11)

if(VERSOR_BUILD_TESTS)
  # The tour checks each example against its analytic value and exits 1 if one disagrees.
  add_test(NAME app.tour COMMAND versor tour)
  # The device list is printed (ALSA's null device at least, or none) and the exit code is 0.
  add_test(NAME app.devices COMMAND versor devices)
endif()
