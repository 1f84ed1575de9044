# Installs the build VERSOR_BUILD into PREFIX (from its compiled libraries: nothing is rebuilt), checks
# that the exported targets name no folder of the source or build tree and carry none of the build's own
# flags (-Werror, -march), then configures, builds and runs the consumer project against PREFIX alone,
# and runs the installed versor executable.
# Run as: cmake -DVERSOR_BUILD=... -DVERSOR_SOURCE=... -DCONFIG=... -DPREFIX=... -DCONSUMER_SOURCE=...
#   -DCONSUMER_BUILD=... -DGENERATOR=... -DCXX=... [-DLAUNCHER=...] -P run.cmake
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${CONSUMER_BUILD})
set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
run("cmake --install" ${CMAKE_COMMAND} --install ${VERSOR_BUILD} --prefix ${PREFIX} ${config_args})

file(GLOB_RECURSE targets_files ${PREFIX}/*/versorTargets.cmake)
if(NOT targets_files)
  message(FATAL_ERROR "no versorTargets.cmake under ${PREFIX}")
endif()
file(READ ${targets_files} exported)
foreach(forbidden ${VERSOR_SOURCE} ${VERSOR_BUILD} -Werror -march -Wall)
  string(FIND "${exported}" "${forbidden}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${targets_files} names '${forbidden}': the package must stand on its own")
  endif()
endforeach()

set(launcher_arg)
if(LAUNCHER)
  set(launcher_arg -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${CONSUMER_BUILD} -G ${GENERATOR}
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} ${launcher_arg} -DCMAKE_PREFIX_PATH=${PREFIX})
run("building the consumer" ${CMAKE_COMMAND} --build ${CONSUMER_BUILD} --config Release)
file(GLOB_RECURSE consumer ${CONSUMER_BUILD}/consumer)
run("the consumer" ${consumer})
message(STATUS "${out}")

# The installed executable, on the same circle (Pnt: e1 e2 e3 no ni).
run("the installed versor" ${PREFIX}/bin/versor eval "Round::center(point(2,1,0) ^ point(1,2,0) ^ point(0,1,0))")
string(STRIP "${out}" out)
if(NOT out MATCHES "^Pnt: 1 e1 \\+ 1 e2 \\+ 1 no \\+ 1 ni$")
  message(FATAL_ERROR "the installed versor eval printed '${out}', not the centre up(1, 1, 0)")
endif()
message(STATUS "installed versor eval: ${out}")
