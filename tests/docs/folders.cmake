# Every folder a newcomer meets is named on the newcomer's path: each top-level folder of the repository,
# each part under engine/ and tools/, and each part to come, in README.md, docs/architecture.md or
# CONTRIBUTING.md (as `folder` or `folder/`, in backquotes). Build folders, hidden folders other than
# .ci, and folders git does not track are not the repository's.
#   cmake -DSOURCE=<repository> -P folders.cmake
set(text "")
foreach(page README.md docs/architecture.md CONTRIBUTING.md)
  if(NOT EXISTS ${SOURCE}/${page})
    message(FATAL_ERROR "${page} is missing: the newcomer's path is README.md, docs/architecture.md, CONTRIBUTING.md")
  endif()
  file(READ ${SOURCE}/${page} content)
  string(APPEND text "${content}")
endforeach()

find_program(GIT git)
if(GIT AND EXISTS ${SOURCE}/.git)
  execute_process(COMMAND ${GIT} -C ${SOURCE} ls-files OUTPUT_VARIABLE tracked OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" tracked "${tracked}")
else()
  file(GLOB_RECURSE tracked RELATIVE ${SOURCE} ${SOURCE}/*)
endif()

set(folders osc render web)  # the parts to come
foreach(file ${tracked})
  if(file MATCHES "^(build[^/]*)/")
    continue()
  endif()
  if(file MATCHES "^([^/]+)/")
    list(APPEND folders ${CMAKE_MATCH_1})
  endif()
  if(file MATCHES "^((engine|tools)/[^/]+)/")
    list(APPEND folders ${CMAKE_MATCH_1})
  endif()
endforeach()
list(REMOVE_DUPLICATES folders)

set(missing "")
foreach(folder ${folders})
  string(FIND "${text}" "`${folder}`" a)
  string(FIND "${text}" "`${folder}/" b)
  if(a EQUAL -1 AND b EQUAL -1)
    list(APPEND missing ${folder})
  endif()
endforeach()
list(LENGTH folders count)
if(missing)
  message(FATAL_ERROR "folders that README.md, docs/architecture.md and CONTRIBUTING.md do not name: ${missing}")
endif()
message(STATUS "docs.folders: all ${count} folders named (${folders})")
