# versor taken in by another project with FetchContent (subproject.cmake): its tests, benchmarks and
# executable left out, the parent's flags and build type kept, its warnings on its own targets only.
add_test(NAME install.subproject
  COMMAND ${CMAKE_COMMAND} -DVERSOR_SOURCE=${PROJECT_SOURCE_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/subproject
    -DBUILD=${CMAKE_CURRENT_BINARY_DIR}/subproject -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
    "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}" -P ${CMAKE_CURRENT_SOURCE_DIR}/subproject.cmake)
set_tests_properties(install.subproject PROPERTIES TIMEOUT 300)

# The installed package as another project uses it (run.cmake): this build installed into a prefix in
# the build tree, then the consumer project (consumer/) configured against it with find_package(versor),
# built and run; and the installed `versor` executable run. Needs the parts the consumer uses.
if(NOT VERSOR_INSTALL OR NOT TARGET versor_runtime OR NOT TARGET versor_audio)
  return()
endif()
add_test(NAME install.package
  COMMAND ${CMAKE_COMMAND}
    -DVERSOR_BUILD=${PROJECT_BINARY_DIR} -DVERSOR_SOURCE=${PROJECT_SOURCE_DIR} -DCONFIG=$<CONFIG>
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DCONSUMER_BUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER} "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
set_tests_properties(install.package PROPERTIES TIMEOUT 300)
