# render/: the picture (docs/render.md). versor::render holds the element layer (CGA elements to draw
# lists: no GL), the camera (a sim::Frame), the GL 3.3 layer, offscreen EGL frames and PNG files, and —
# when the Scene is built — the Scene's picture and stills. Needs libepoxy, GLM, libpng, FreeType (and
# a font: fonts-dejavu-core), GLFW for the live window, libdeflate for the PNGs' compression.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VERSOR_EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(VERSOR_FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(VERSOR_GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(VERSOR_DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(PNG REQUIRED)
find_package(glm CONFIG QUIET)
find_package(Threads REQUIRED)

set(versor_render_sources src/draw.cpp src/camera.cpp src/gl_renderer.cpp src/offscreen.cpp src/png.cpp src/text.cpp src/window.cpp)
# The Scene's picture: engine/scene is added after this folder, so its target is looked for by name.
set(versor_render_scene OFF)
if(TARGET versor_runtime AND NOT "scene" IN_LIST VERSOR_WITHOUT AND NOT "audio" IN_LIST VERSOR_WITHOUT)
  set(versor_render_scene ON)
  file(GLOB versor_render_scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/scene/*.cpp)
  list(APPEND versor_render_sources ${versor_render_scene_sources})
endif()

add_library(versor_render STATIC ${versor_render_sources})
add_library(versor::render ALIAS versor_render)
target_include_directories(versor_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(versor_render PUBLIC versor_runtime versor_sim
  PRIVATE PkgConfig::VERSOR_EPOXY PkgConfig::VERSOR_FREETYPE PkgConfig::VERSOR_GLFW PkgConfig::VERSOR_DEFLATE PNG::PNG Threads::Threads)
if(TARGET glm::glm)
  target_link_libraries(versor_render PRIVATE glm::glm)
endif()
if(versor_render_scene)
  target_link_libraries(versor_render PUBLIC versor_scene)
  target_compile_definitions(versor_render PUBLIC VERSOR_RENDER_HAVE_SCENE=1)
endif()
