# audio/: oscillators, voices, spatialisers (stereo, VBAP, HOA, binaural), the engine, devices, files.
# The pkg-config modules: sound files, the FFT of the HRIR convolution (float), SOFA HRTFs, devices.
# The installed package's versorConfig.cmake looks for the same list (cmake/install.cmake).
set(VERSOR_AUDIO_PKG_MODULES sndfile fftw3f libmysofa portaudio-2.0)
set(VERSOR_AUDIO_PKG_MODULES ${VERSOR_AUDIO_PKG_MODULES} PARENT_SCOPE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(VERSOR_AUDIO_DEPS REQUIRED IMPORTED_TARGET ${VERSOR_AUDIO_PKG_MODULES})
find_package(tomlplusplus CONFIG REQUIRED)
find_package(Threads REQUIRED)

# DSP units are header-only (one per header); the set-up heavy parts and the library glue are here.
add_library(versor_audio STATIC
  src/rt_guard.cpp src/engine.cpp src/engine_grouped.cpp src/kernels.cpp src/vbap.cpp src/ambisonics.cpp src/binaural.cpp src/layout.cpp src/channels.cpp
  src/sound_file.cpp src/offline.cpp src/recorder.cpp src/device.cpp
  src/sphere_versor.cpp src/field_matrix.cpp src/t_designs.cpp src/field.cpp)
add_library(versor::audio ALIAS versor_audio)
# No floating-point traps are ever enabled here, and GCC only if-converts (and so vectorises) a loop
# with conditional stores around the sine (EmissionHistory::render) when it may assume that; nor is
# errno read after a square root, and only without it does a loop of std::sqrt vectorise
# (emission_geometry.cpp). Neither changes a result.
target_compile_options(versor_audio PRIVATE -fno-trapping-math -fno-math-errno)
# The per-sample loops (src/kernels.hpp), compiled once per instruction set into the namespace the
# engine's table names; their -march comes after the project's own (-march=native when asked), so it
# wins. AVX-512 with 512-bit vectors: the loops are written for 16 lanes (simd.hpp).
set(VERSOR_AUDIO_ISAS avx512 avx2 scalar)
set(VERSOR_AUDIO_MARCH_avx512 -march=x86-64-v4 -mprefer-vector-width=512)
set(VERSOR_AUDIO_MARCH_avx2 -march=x86-64-v3)
set(VERSOR_AUDIO_MARCH_scalar -march=x86-64)
foreach(isa ${VERSOR_AUDIO_ISAS})
  add_library(versor_audio_${isa} OBJECT src/emission_render.cpp src/voice_render.cpp src/delay_render.cpp
              src/voice_mix.cpp src/emission_geometry.cpp)
  target_compile_options(versor_audio_${isa} PRIVATE ${VERSOR_AUDIO_MARCH_${isa}} -fno-trapping-math -fno-math-errno)
  target_compile_definitions(versor_audio_${isa} PRIVATE VERSOR_AUDIO_ISA_NS=isa_${isa})
  target_include_directories(versor_audio_${isa} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(versor_audio_${isa} PRIVATE versor::ga)
  target_sources(versor_audio PRIVATE $<TARGET_OBJECTS:versor_audio_${isa}>)
endforeach()
target_include_directories(versor_audio PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Positions and orientations are the algebra's Vec and Rot (header-only versor::ga).
target_link_libraries(versor_audio PUBLIC versor::ga versor::ga_batch PkgConfig::VERSOR_AUDIO_DEPS Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus versor::geo)
versor_install(versor_audio audio HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
