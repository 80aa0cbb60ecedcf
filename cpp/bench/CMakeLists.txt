# What every experiment binary shares: context, flags, verified scenes and timed bodies.
add_library(bvhlab_bench STATIC args.cpp context.cpp harness.cpp prepared.cpp progress_reporter.cpp timed.cpp)
target_include_directories(bvhlab_bench PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(bvhlab_bench PUBLIC bvhlab benchmark::benchmark)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
target_compile_definitions(bvhlab_bench PRIVATE
  BVHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BVHLAB_VERSION="${PROJECT_VERSION}"
  BVHLAB_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  BVHLAB_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}")
