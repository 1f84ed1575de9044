# osc/: the control surface's core — the OSC decoder and dispatcher, the address space built from the
# Scene, the render-thread session and the UDP/TCP server (docs/osc.md). Needs the Scene (engine/scene,
# added after this folder: its target is linked by name and resolved at generate time).
if(scene IN_LIST VERSOR_WITHOUT OR runtime IN_LIST VERSOR_WITHOUT OR NOT TARGET versor_audio)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(VERSOR_OSC_DEPS REQUIRED IMPORTED_TARGET liblo)
find_package(Threads REQUIRED)
file(GLOB versor_osc_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(versor_osc STATIC ${versor_osc_sources})
add_library(versor::osc ALIAS versor_osc)
target_include_directories(versor_osc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(versor_osc PUBLIC versor_scene versor_audio Threads::Threads PRIVATE PkgConfig::VERSOR_OSC_DEPS)
