# Configures the project in subproject/ (which takes versor in with FetchContent) with a release flag
# of its own and no build type, builds its one program and runs it.
# Run as: cmake -DVERSOR_SOURCE=... -DSOURCE=... -DBUILD=... -DGENERATOR=... -DCXX=... [-DLAUNCHER=...] -P subproject.cmake
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${BUILD})
set(launcher_arg)
if(LAUNCHER)
  set(launcher_arg -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("configuring the parent project" ${CMAKE_COMMAND} -S ${SOURCE} -B ${BUILD} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
  ${launcher_arg} -DVERSOR_SOURCE=${VERSOR_SOURCE} "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG")
run("building the parent project" ${CMAKE_COMMAND} --build ${BUILD} --target parent)
run("the parent's program" ${BUILD}/parent)
message(STATUS "${out}")
