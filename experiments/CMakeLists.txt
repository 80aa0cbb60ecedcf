# One Google Benchmark binary per experiment: experiments/NAME.cpp -> bin/bench_NAME, declared
# (what to run, with which arguments and repetitions) by experiments/NAME.json. Without Embree
# (BVHLAB_WITH_EMBREE=OFF) the experiments that trace Embree beside bvhlab are not built, and
# bin/bvhlab_build.json says why, for the runner to skip them.
file(GLOB EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(with_embree_only embree secondary)
set(skipped "")
foreach(source ${EXPERIMENT_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  if(name IN_LIST with_embree_only AND NOT BVHLAB_WITH_EMBREE)
    list(APPEND skipped "\"bench_${name}\": \"Embree was not built (configured with -DBVHLAB_WITH_EMBREE=OFF)\"")
    continue()
  endif()
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE bvhlab_bench)
  bvhlab_own_target(bench_${name})
  set(last_experiment bench_${name})
endforeach()
foreach(name ${with_embree_only})
  set(target bench_${name})
  if(TARGET ${target})
    target_link_libraries(${target} PRIVATE bvhlab_embree)
  endif()
endforeach()
if(BVHLAB_WITH_EMBREE)
  set(with_embree true)
else()
  set(with_embree false)
endif()
list(JOIN skipped ", " skipped_entries)
file(WRITE ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/bvhlab_build.json
  "{\"with_embree\": ${with_embree}, \"skipped_binaries\": {${skipped_entries}}}\n")

# The flags the results record are the flags the compiler got.
add_test(NAME recorded_compiler_flags
  COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:${last_experiment}> -DTARGET=bvhlab_bench
          -DCOMPILE_COMMANDS=${PROJECT_BINARY_DIR}/compile_commands.json
          -DSOURCE=${PROJECT_SOURCE_DIR}/cpp/bench/context.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/check_recorded_flags.cmake)

# The homework table as the homework's compiler flags built it (-O2): its own copy of the code.
add_subdirectory(o2)
