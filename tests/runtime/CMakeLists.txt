# Tests of the run-time layer: the dispatch tables (CGA and G3) against the compile-time products and the
# reference model, the expression language (each construct, each error), G3 sessions and the mixing of
# algebras, the garden's functions by namespace name (curved spaces, Round::split, ...), the JSON format,
# the CLI, the parser corpus.
add_executable(runtime_tests
  dispatch_test.cpp language_test.cpp errors_test.cpp json_test.cpp cli_test.cpp corpus_test.cpp
  g3_test.cpp garden_test.cpp precedence_test.cpp lexer_test.cpp
  function_set_test.cpp expression_test.cpp alloc_counter.cpp)
target_link_libraries(runtime_tests PRIVATE versor::runtime versor::ga_reference GTest::gtest_main)
target_compile_options(runtime_tests PRIVATE -O1)
target_compile_definitions(runtime_tests PRIVATE
  VERSOR_EXECUTABLE="$<TARGET_FILE:versor>"
  VERSOR_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
add_dependencies(runtime_tests versor)
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60)

# The libFuzzer target of the parser, only with clang (not part of the default build; the library's
# sources are compiled again with clang, instrumented, one object each):
#   cmake --build <dir> --target runtime_fuzz && <dir>/tests/runtime/runtime_fuzz_parser -max_total_time=60 corpus
find_program(VERSOR_CLANGXX NAMES clang++-14)
if(VERSOR_CLANGXX)
  include(${PROJECT_SOURCE_DIR}/engine/runtime/src/sources.cmake)
  # The include folders are versor_runtime's (with those of the targets it links).
  set(fuzz_flags -std=c++20 -O1 -g -fsanitize=fuzzer-no-link,address,undefined
    "-I$<JOIN:$<TARGET_PROPERTY:versor_runtime,INTERFACE_INCLUDE_DIRECTORIES>,$<SEMICOLON>-I>")
  set(fuzz_objects)
  foreach(src ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_parser.cpp ${VERSOR_RUNTIME_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    set(obj ${CMAKE_CURRENT_BINARY_DIR}/fuzz_objects/${name}.o)
    add_custom_command(OUTPUT ${obj}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/fuzz_objects
      COMMAND ${VERSOR_CLANGXX} ${fuzz_flags} -MD -MF ${obj}.d -c ${src} -o ${obj}
      DEPENDS ${src} DEPFILE ${obj}.d VERBATIM COMMAND_EXPAND_LISTS)
    list(APPEND fuzz_objects ${obj})
  endforeach()
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/runtime_fuzz_parser
    COMMAND ${VERSOR_CLANGXX} -fsanitize=fuzzer,address,undefined ${fuzz_objects}
      -o ${CMAKE_CURRENT_BINARY_DIR}/runtime_fuzz_parser
    DEPENDS ${fuzz_objects}
    COMMENT "Linking the libFuzzer target runtime_fuzz_parser (clang++-14)" VERBATIM)
  add_custom_target(runtime_fuzz DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/runtime_fuzz_parser)
endif()
