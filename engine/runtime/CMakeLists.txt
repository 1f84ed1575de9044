# engine/runtime: the run-time layer (type-erased values, the dispatch tables, the expression language and
# its bindings of the garden). It sits above the algebra and the garden (engine/ga, engine/geo); the
# sources are listed in src/sources.cmake, which the libFuzzer target of tests/runtime also reads.
include(${CMAKE_CURRENT_SOURCE_DIR}/src/sources.cmake)
add_library(versor_runtime STATIC ${VERSOR_RUNTIME_SOURCES})
add_library(versor::runtime ALIAS versor_runtime)
target_include_directories(versor_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(versor_runtime PUBLIC versor_engine)
versor_install(versor_runtime runtime HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
