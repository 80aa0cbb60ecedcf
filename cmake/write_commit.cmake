# cmake -DSOURCE_DIR=... -DOUTPUT=... -P write_commit.cmake
# Writes OUTPUT, a header naming the code commit SOURCE_DIR is at ("<sha>", "<sha>-dirty" or
# "unknown"), and rewrites it only when that changed, so that an unchanged commit rebuilds nothing.
# Changes to results and reports are what runs write; only the code makes a commit dirty.
# The last commit that changed the code, not HEAD: a commit that only adds results or reports
# leaves the header as it was, so the tool is not relinked and its measurements not made again.
execute_process(COMMAND git -C "${SOURCE_DIR}" log -1 --format=%H -- . ":!results" ":!reports"
                OUTPUT_VARIABLE sha OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE sha_status ERROR_QUIET)
if(NOT sha_status EQUAL 0 OR sha STREQUAL "")
  set(commit "unknown")
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
                          -- . ":!results" ":!reports"
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes STREQUAL "")
    set(commit "${sha}")
  else()
    set(commit "${sha}-dirty")
  endif()
endif()
set(text "#pragma once\n// Generated at build time by cmake/write_commit.cmake.\n#define BVHLAB_GIT_COMMIT \"${commit}\"\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
