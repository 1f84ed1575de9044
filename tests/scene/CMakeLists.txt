# Tests of engine/scene: every *_test.cpp here is one idea.
file(GLOB scene_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT TARGET versor::scene OR NOT scene_test_sources)
  return()
endif()
add_executable(scene_tests ${scene_test_sources})
target_link_libraries(scene_tests PRIVATE versor::scene GTest::gtest_main)
target_compile_definitions(scene_tests PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERSOR_SCENE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(scene_tests PRIVATE -O1)
# The key table of the patch loader (a private header of engine/scene), for the documentation tests.
target_link_libraries(scene_tests PRIVATE versor_scene_internals)
gtest_discover_tests(scene_tests DISCOVERY_TIMEOUT 60)

# The libFuzzer target of the patch loader, only with clang (not part of the default build; the loader's
# sources are compiled again with clang, instrumented, one object each, and linked with the system's
# toml++, the parser the engine uses):
#   cmake --build <dir> --target scene_fuzz
#   <dir>/tests/scene/scene_fuzz_patch -max_total_time=300 <corpus> tests/scene/bad_patches tests/scene/good_patches
# (toml++ 3.3 compiled into the target instead stops on two defects of its own that its release build
# passes by: a debug assertion in parse_key on "[[=", marzer/tomlplusplus pull request 301, and an
# unreachable branch for U+00A1-U+0499 in its whitespace test, issue 190, pull request 305; the
# Debian library gives the syntax error, or the string, for every one of those code points.)
find_program(VERSOR_CLANGXX NAMES clang++-14)
if(VERSOR_CLANGXX)
  file(GLOB scene_fuzz_sources ${PROJECT_SOURCE_DIR}/engine/scene/src/patch_*.cpp)
  # The include folders are versor_scene's (with those of the targets it links) and the loader's own.
  set(scene_fuzz_flags -std=c++20 -O1 -g -fsanitize=fuzzer-no-link,address,undefined -DTOML_HEADER_ONLY=0
    -DTOML_SHARED_LIB=1
    -DVERSOR_FUZZ_FOLDER="${CMAKE_CURRENT_SOURCE_DIR}/bad_patches"
    "-I$<JOIN:$<TARGET_PROPERTY:versor_scene,INTERFACE_INCLUDE_DIRECTORIES>,$<SEMICOLON>-I>"
    "-I$<JOIN:$<TARGET_PROPERTY:versor_scene_internals,INTERFACE_INCLUDE_DIRECTORIES>,$<SEMICOLON>-I>")
  set(scene_fuzz_objects)
  foreach(src ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_patch.cpp ${scene_fuzz_sources}
      ${PROJECT_SOURCE_DIR}/engine/scene/src/diagnostic.cpp ${PROJECT_SOURCE_DIR}/engine/runtime/src/error.cpp)
    get_filename_component(name ${src} NAME_WE)
    set(obj ${CMAKE_CURRENT_BINARY_DIR}/fuzz_objects/${name}.o)
    add_custom_command(OUTPUT ${obj}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/fuzz_objects
      COMMAND ${VERSOR_CLANGXX} ${scene_fuzz_flags} -MD -MF ${obj}.d -c ${src} -o ${obj}
      DEPENDS ${src} DEPFILE ${obj}.d VERBATIM COMMAND_EXPAND_LISTS)
    list(APPEND scene_fuzz_objects ${obj})
  endforeach()
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/scene_fuzz_patch
    COMMAND ${VERSOR_CLANGXX} -fsanitize=fuzzer,address,undefined ${scene_fuzz_objects} -ltomlplusplus
      -o ${CMAKE_CURRENT_BINARY_DIR}/scene_fuzz_patch
    DEPENDS ${scene_fuzz_objects}
    COMMENT "Linking the libFuzzer target scene_fuzz_patch (clang++-14)" VERBATIM)
  add_custom_target(scene_fuzz DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/scene_fuzz_patch)
endif()

# The step under the audio tests' allocation trap (its own executable: the trap replaces malloc).
add_executable(scene_alloc_tests alloc/step_alloc_test.cpp ${PROJECT_SOURCE_DIR}/tests/audio/alloc_hook.cpp)
target_link_libraries(scene_alloc_tests PRIVATE versor::scene GTest::gtest_main)
target_compile_definitions(scene_alloc_tests PRIVATE VERSOR_SCENE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(scene_alloc_tests DISCOVERY_TIMEOUT 60)
