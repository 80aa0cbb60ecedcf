# One Google Benchmark binary per experiment: experiments/NAME.cpp -> bin/bench_NAME, declared
# (what to run, with which arguments and repetitions) by experiments/NAME.json.
file(GLOB EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${EXPERIMENT_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE bvhlab_bench)
endforeach()
if(TARGET bench_embree)
  target_link_libraries(bench_embree PRIVATE bvhlab_embree)
endif()
