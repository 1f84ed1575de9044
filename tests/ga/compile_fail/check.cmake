# Compile one snippet that must fail, and check the compiler says what the snippet's first line
# ("// expect: <message>") promises. Run as: cmake -DCXX=... -DFLAGS=... -DSRC=... -P check.cmake
# (FLAGS: the compiler's options, or @<file> naming a response file of them).
file(STRINGS "${SRC}" first LIMIT_COUNT 1)
string(REGEX REPLACE "^// expect: " "" expected "${first}")
separate_arguments(flags UNIX_COMMAND "${FLAGS}")
execute_process(COMMAND "${CXX}" ${flags} -fsyntax-only "${SRC}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "${SRC} compiled, but must fail with: ${expected}")
endif()
string(FIND "${err}" "${expected}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${SRC} failed without the message '${expected}':\n${err}")
endif()
message(STATUS "refused as expected: ${expected}")
