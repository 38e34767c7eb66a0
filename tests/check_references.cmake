# The repository must stand on its own: no tracked file outside docs/ may point at reference
# material a clone does not have (the shared reference folder, its REMUS 100 notes, the
# research notes), and every anchor of docs/references.md a file cites must exist.
# Run as: cmake -DSOURCE_DIR=<repo> -P check_references.cmake
# The patterns are written so that this file does not match them itself.

cmake_minimum_required(VERSION 3.20)

if(NOT SOURCE_DIR)
  message(FATAL_ERROR "pass -DSOURCE_DIR=<repository root>")
endif()

# The tracked files when this is a git checkout; otherwise (an exported tree) every file that is
# not a build folder.
set(files "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" ls-files
    WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE listing RESULT_VARIABLE git_result)
  if(git_result EQUAL 0)
    string(REPLACE "\n" ";" files "${listing}")
  endif()
endif()
if(NOT files)
  file(GLOB_RECURSE files RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/*")
  list(FILTER files EXCLUDE REGEX "^(build[^/]*|\\.git)/")
endif()

set(external_pattern "\\.\\./shared|remus100\\.md|notes/anchor[s]")
set(anchor_pattern "docs/references\\.md#[A-Za-z0-9_-]+")

file(READ "${SOURCE_DIR}/docs/references.md" references)
string(REGEX MATCHALL "<a id=\"[A-Za-z0-9_-]+\"" anchor_tags "${references}")
set(anchors "")
foreach(tag IN LISTS anchor_tags)
  string(REGEX REPLACE "<a id=\"([A-Za-z0-9_-]+)\"" "\\1" anchor "${tag}")
  list(APPEND anchors "${anchor}")
endforeach()

set(problems "")
foreach(file IN LISTS files)
  if(file STREQUAL "" OR NOT EXISTS "${SOURCE_DIR}/${file}" OR IS_DIRECTORY "${SOURCE_DIR}/${file}")
    continue()
  endif()
  if(NOT file MATCHES "^docs/")
    file(STRINGS "${SOURCE_DIR}/${file}" lines REGEX "${external_pattern}")
    foreach(line IN LISTS lines)
      string(APPEND problems "${file}: names material outside the repository: ${line}\n")
    endforeach()
  endif()
  file(STRINGS "${SOURCE_DIR}/${file}" lines REGEX "${anchor_pattern}")
  foreach(line IN LISTS lines)
    string(REGEX MATCHALL "${anchor_pattern}" citations "${line}")
    foreach(citation IN LISTS citations)
      string(REGEX REPLACE "^docs/references\\.md#" "" anchor "${citation}")
      if(NOT anchor IN_LIST anchors)
        string(APPEND problems "${file}: cites ${citation}, which docs/references.md lacks\n")
      endif()
    endforeach()
  endforeach()
endforeach()

list(LENGTH files file_count)
if(problems)
  message(FATAL_ERROR "${problems}")
endif()
message(STATUS "${file_count} files checked")
