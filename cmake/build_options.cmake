# The compile options of the project's own targets (docs/building.md): -Wall -Wextra always, -Werror with
# VERSOR_WERROR, -march=native with VERSOR_NATIVE. They are put first among each target's own options,
# where a directory's options would be, so that an option a target adds later wins (ga_portable_tests'
# -march=x86-64), and they stay private to the target: a parent project's targets and the installed
# package's consumers never see them.
function(versor_apply_build_options dir)
  set(options -Wall -Wextra)
  if(VERSOR_WERROR)
    list(APPEND options -Werror)
  endif()
  if(VERSOR_NATIVE)
    list(APPEND options -march=native)
  endif()
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$")
      get_target_property(own ${target} COMPILE_OPTIONS)
      if(NOT own)
        set(own)
      endif()
      set_property(TARGET ${target} PROPERTY COMPILE_OPTIONS ${options} ${own})
    endif()
  endforeach()
  get_property(subdirectories DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdirectory ${subdirectories})
    versor_apply_build_options(${subdirectory})
  endforeach()
endfunction()
