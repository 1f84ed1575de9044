# engine/ga: the compile-time algebra (header-only) and the reference model (the tests' oracle).
# Include folders: the part's include/ tree in the build, <prefix>/include once installed (cmake/install.cmake).
add_library(versor_ga INTERFACE)
add_library(versor::ga ALIAS versor_ga)
target_include_directories(versor_ga INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/ga/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The headers are C++20; a consumer of the installed package is compiled as C++20 too.
target_compile_features(versor_ga INTERFACE cxx_std_20)
versor_install(versor_ga ga HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/ga/include)

add_library(versor_ga_reference STATIC ga/src/reference.cpp)
add_library(versor::ga_reference ALIAS versor_ga_reference)
target_link_libraries(versor_ga_reference PUBLIC versor_ga)

# The run-time choice of instruction set (versor/ga/isa.hpp, also the audio engine's) and the batch
# transform on it (versor/ga/batch_isa.hpp): its loop compiled for AVX-512, AVX2 and baseline x86-64 by
# target attributes in one file.
add_library(versor_ga_batch STATIC ga/src/isa.cpp ga/src/batch_isa.cpp)
add_library(versor::ga_batch ALIAS versor_ga_batch)
target_link_libraries(versor_ga_batch PUBLIC versor_ga)
versor_install(versor_ga_batch ga_batch)

# engine/geo: the garden of geometry (header-only).
add_library(versor_geo INTERFACE)
add_library(versor::geo ALIAS versor_geo)
target_include_directories(versor_geo INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/geo/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(versor_geo INTERFACE versor_ga)
# SLEEF (libsleef-dev): sin/cos and atan2 of the exponentials and logarithms (geo/detail/trig.hpp).
find_library(VERSOR_SLEEF_LIBRARY sleef)
if(NOT VERSOR_SLEEF_LIBRARY)
  message(FATAL_ERROR "engine/geo needs SLEEF's libsleef (Debian: libsleef-dev; make deps installs it)")
endif()
target_link_libraries(versor_geo INTERFACE sleef)
versor_install(versor_geo geo HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/geo/include)

# versor::engine: the public face, <versor/cga.hpp>.
add_library(versor_engine INTERFACE)
add_library(versor::engine ALIAS versor_engine)
target_include_directories(versor_engine INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(versor_engine INTERFACE versor_ga versor_geo)
versor_install(versor_engine engine HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)

# engine/runtime: the run-time layer, above the algebra and the garden (engine/runtime/CMakeLists.txt);
# VERSOR_WITHOUT=runtime leaves it out (and with it `versor eval` and `versor table`).
if(NOT "runtime" IN_LIST VERSOR_WITHOUT)
  add_subdirectory(runtime)
endif()

# engine/sim: Frame, Chain, Field and the fluids. The solvers (Chain's inverse kinematics, the fluid
# operations, the hyper fluid and twist field) are compiled here once, for float and double; the small
# parts (Frame, Field, Arm3, the classes' accessors) stay inline in the headers.
add_library(versor_sim STATIC sim/src/chain.cpp sim/src/hyper_fluid.cpp sim/src/stable_fluid.cpp)
add_library(versor::sim ALIAS versor_sim)
target_include_directories(versor_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sim/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(versor_sim PUBLIC versor_geo)
versor_install(versor_sim sim HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/sim/include)
