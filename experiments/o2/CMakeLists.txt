# bench_homework_table_o2: the homework table built as the homework was, with gcc -O2 and no
# -march=native (its MIPS R4400 build), beside bench_homework_table's -O3 -march=native. Every
# line of bvhlab code it runs is compiled so: it links copies of the libraries of this project
# that bench_homework_table links (NAME_o2, made in this directory from NAME's own sources and
# settings), never those. Its results name the experiment homework_table_o2.

# This directory's flags are the build's without any -O level, -march or -mtune, plus -O2.
foreach(flags CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_DEBUG CMAKE_CXX_FLAGS_RELEASE
        CMAKE_CXX_FLAGS_RELWITHDEBINFO CMAKE_CXX_FLAGS_MINSIZEREL)
  string(REGEX REPLACE "(^| )-(O[^ ]*|march=[^ ]*|mtune=[^ ]*)" "" ${flags} "${${flags}}")
  string(STRIP "${${flags}}" ${flags})
endforeach()
string(STRIP "${CMAKE_CXX_FLAGS} -O2" CMAKE_CXX_FLAGS)

# Makes NAME_o2, a library or executable of NAME's sources with NAME's compile settings and this
# directory's flags, linking the _o2 copy (made here too) of each library of this project that
# NAME links, plainly or only at link time.
function(bvhlab_o2_copy name)
  if(TARGET ${name}_o2)
    return()
  endif()
  get_target_property(type ${name} TYPE)
  get_target_property(dir ${name} SOURCE_DIR)
  get_target_property(sources ${name} SOURCES)
  list(TRANSFORM sources PREPEND ${dir}/ REGEX "^[^/]")
  if(type STREQUAL "EXECUTABLE")
    add_executable(${name}_o2 ${sources})
  else()
    add_library(${name}_o2 STATIC ${sources})
  endif()
  foreach(property COMPILE_DEFINITIONS COMPILE_OPTIONS INCLUDE_DIRECTORIES
          INTERFACE_COMPILE_DEFINITIONS INTERFACE_COMPILE_OPTIONS INTERFACE_INCLUDE_DIRECTORIES
          LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(values ${name} ${property})
    if(NOT values)
      continue()
    endif()
    set(copied "")
    foreach(value IN LISTS values)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" linked "${value}")
      if(property MATCHES "LINK_LIBRARIES$" AND TARGET "${linked}")
        get_target_property(imported ${linked} IMPORTED)
        get_target_property(linked_type ${linked} TYPE)
        if(NOT imported AND linked_type STREQUAL "STATIC_LIBRARY")
          bvhlab_o2_copy(${linked})
          string(REPLACE "${linked}" "${linked}_o2" value "${value}")
        endif()
      endif()
      list(APPEND copied "${value}")
    endforeach()
    set_property(TARGET ${name}_o2 PROPERTY ${property} "${copied}")
  endforeach()
endfunction()

bvhlab_o2_copy(bench_homework_table)
bvhlab_write_cxx_flags(bvhlab_bench_o2 "_o2")

# It records what its context.cpp was compiled with, which is -O2 and no -march or -mtune, as is
# every object compiled here (objects name this directory, relative to the build's).
file(RELATIVE_PATH objects ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME recorded_compiler_flags_o2
  COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:bench_homework_table_o2> -DTARGET=bvhlab_bench_o2
          -DCOMPILE_COMMANDS=${PROJECT_BINARY_DIR}/compile_commands.json
          -DSOURCE=${PROJECT_SOURCE_DIR}/cpp/bench/context.cpp
          -DREQUIRE=-O2 "-DFORBID=^-(O[^2].*|O2.+|march=.*|mtune=.*)$"
          -DOBJECTS_UNDER=${objects}/
          -P ${PROJECT_SOURCE_DIR}/cmake/check_recorded_flags.cmake)
