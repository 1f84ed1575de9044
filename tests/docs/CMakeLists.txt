# The docs that are run: every ```cpp block of README.md and docs/*.md compiled into one program and
# run (its value comments checked), and every `versor …` command the pages show run and its output
# compared (CONTRIBUTING.md, "Docs that are run"). The pages use every part, so these tests are built
# only when every part is; drift/ holds a page that drifted on purpose, to show that both catch it.

# README.md → docs/architecture.md → CONTRIBUTING.md name every folder and every part between them.
add_test(NAME docs.folders COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -P
  ${CMAKE_CURRENT_SOURCE_DIR}/folders.cmake)

if(NOT TARGET versor::scene OR NOT TARGET versor::runtime OR NOT TARGET versor::sim)
  message(STATUS "tests/docs: the C++ blocks and commands left out (the pages use every part; VERSOR_WITHOUT leaves one out)")
  return()
endif()

add_executable(cpp_blocks_gen cpp_blocks_gen.cpp)
add_executable(docs_commands docs_commands.cpp)

file(GLOB docs_pages CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/docs/*.md)
set(docs_pages README.md ${docs_pages})
set(docs_headers
  --headers versor/geo=${PROJECT_SOURCE_DIR}/engine/geo/include/versor/geo
  --headers versor/sim=${PROJECT_SOURCE_DIR}/engine/sim/include/versor/sim
  --headers versor/runtime=${PROJECT_SOURCE_DIR}/engine/runtime/include/versor/runtime
  --headers versor/scene=${PROJECT_SOURCE_DIR}/engine/scene/include/versor/scene)

# One generated source a page (its blocks, each a function), all linked into one program.
function(versor_docs_program target folder)
  set(sources)
  foreach(page ${ARGN})
    string(MAKE_C_IDENTIFIER ${page} id)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/${target}_pages/${id}.cpp)
    add_custom_command(OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/${target}_pages
      COMMAND cpp_blocks_gen --page ${folder}/${page} --name ${page} --out ${out} ${docs_headers}
      DEPENDS cpp_blocks_gen ${folder}/${page}
      COMMENT "Extracting the C++ blocks of ${page}" VERBATIM)
    list(APPEND sources ${out})
  endforeach()
  add_executable(${target} docs_cpp_main.cpp ${sources})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE versor::engine versor::scene)
  # The snippets are for reading: unused names and the like are theirs to have.
  target_compile_options(${target} PRIVATE -O1 -Wno-unused -Wno-unused-variable -Wno-unused-but-set-variable)
endfunction()

versor_docs_program(docs_cpp ${PROJECT_SOURCE_DIR} ${docs_pages})
# From the repository, so that the pages' paths (patches/…) are found.
add_test(NAME docs.cpp COMMAND docs_cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_test(NAME docs.commands COMMAND docs_commands --bin $<TARGET_FILE_DIR:versor> --source ${PROJECT_SOURCE_DIR}
  ${docs_pages})

# The page that drifted: one value comment of four and two outputs of five are wrong, and each is found.
# (No ';' in these patterns: CMake would split a pattern there into two, either of which passes.)
versor_docs_program(docs_cpp_drift ${CMAKE_CURRENT_SOURCE_DIR} drift/drift.md)
add_test(NAME docs.cpp_drift COMMAND docs_cpp_drift)
set_tests_properties(docs.cpp_drift PROPERTIES PASS_REGULAR_EXPRESSION
  "drift/drift.md:9: the comment says 3 \\(3\\), the value is 2.*3 C\\+\\+ blocks run, 4 value comments checked, 1 failed. 1 blocks marked not compiled")
add_test(NAME docs.commands_drift COMMAND docs_commands --bin $<TARGET_FILE_DIR:versor>
  --source ${CMAKE_CURRENT_SOURCE_DIR} drift/drift.md)
set_tests_properties(docs.commands_drift PROPERTIES PASS_REGULAR_EXPRESSION
  "drift/drift.md:34: versor eval '1 \\+ 1'.*drift/drift.md:49: versor eval.*5 commands run, 2 failed. 1 blocks marked not run")
