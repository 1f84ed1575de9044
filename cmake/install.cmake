# The install rules and the exported package (docs/building.md, Installing): each part's public headers
# (its include/ tree) and static library, the versor executable, and in lib/cmake/versor/ the exported
# targets (versorTargets.cmake), versorConfig.cmake (which finds what the libraries need) and
# versorConfigVersion.cmake, so that another project's find_package(versor CONFIG REQUIRED) gives
# versor::engine, versor::sim, versor::runtime, versor::audio, versor::scene and versor::versor.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(VERSOR_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/versor)
set_property(GLOBAL PROPERTY VERSOR_INSTALLED_PARTS)

# versor_install(<target> <name> [HEADERS <include dir>]): installs <target> as versor::<name>, and the
# headers under <include dir> into include/. Nothing without VERSOR_INSTALL.
function(versor_install target name)
  cmake_parse_arguments(arg "" "HEADERS" "" ${ARGN})
  if(NOT VERSOR_INSTALL)
    return()
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT versorTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(arg_HEADERS)
    install(DIRECTORY ${arg_HEADERS}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
  set_property(GLOBAL APPEND PROPERTY VERSOR_INSTALLED_PARTS ${name})
endfunction()

# The exported targets and the package's config and version files, for the parts installed above.
function(versor_install_package)
  if(NOT VERSOR_INSTALL)
    return()
  endif()
  get_property(parts GLOBAL PROPERTY VERSOR_INSTALLED_PARTS)
  # Space-separated, for the config file's text.
  list(JOIN parts " " VERSOR_INSTALLED_PARTS)
  list(JOIN VERSOR_AUDIO_PKG_MODULES " " VERSOR_AUDIO_PKG_MODULES)
  install(EXPORT versorTargets NAMESPACE versor:: DESTINATION ${VERSOR_INSTALL_CMAKEDIR})
  configure_package_config_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/versorConfig.cmake.in
    ${PROJECT_BINARY_DIR}/versorConfig.cmake INSTALL_DESTINATION ${VERSOR_INSTALL_CMAKEDIR})
  # Before 1.0 a minor version may change the interface: only the same major.minor is compatible.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/versorConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/versorConfig.cmake ${PROJECT_BINARY_DIR}/versorConfigVersion.cmake
    DESTINATION ${VERSOR_INSTALL_CMAKEDIR})
endfunction()
