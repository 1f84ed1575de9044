# engine/scene: the Scene (entities moved by versors, features, voices, mappings) and patches (TOML).
# Above the simulation classes, the run-time layer (every expression) and the audio engine.
find_package(tomlplusplus CONFIG REQUIRED)
file(GLOB versor_scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(versor_scene STATIC ${versor_scene_sources})
add_library(versor::scene ALIAS versor_scene)
target_include_directories(versor_scene PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(versor_scene PUBLIC versor::runtime versor::sim versor::audio PRIVATE tomlplusplus::tomlplusplus)
versor_install(versor_scene scene HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The loader's private headers (the key table, patch_keys.hpp), for the documentation tests and the patch
# loader's libFuzzer target of tests/scene; not installed.
add_library(versor_scene_internals INTERFACE)
target_include_directories(versor_scene_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
