# midi/: MIDI input — ports through RtMidi (ALSA or JACK), the decoder and its queue, the patch's [[midi]]
# bindings applied to the Scene between steps, MIDI learn (docs/midi.md). Needs the Scene (engine/scene,
# added after this folder: its target is linked by name and resolved at generate time).
if(scene IN_LIST VERSOR_WITHOUT OR runtime IN_LIST VERSOR_WITHOUT OR NOT TARGET versor_audio)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(VERSOR_MIDI_DEPS REQUIRED IMPORTED_TARGET rtmidi)
find_package(Threads REQUIRED)
file(GLOB versor_midi_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(versor_midi STATIC ${versor_midi_sources})
add_library(versor::midi ALIAS versor_midi)
target_include_directories(versor_midi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(versor_midi PUBLIC versor_scene Threads::Threads PRIVATE PkgConfig::VERSOR_MIDI_DEPS)
