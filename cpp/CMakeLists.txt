# The library, by role: geom/ (rays, spheres, boxes, box tests, the double-precision reference),
# scene/, homework/ (the homework's implicit tree), bvh/ (explicit BVHs, wide/ and packet/),
# trace/ (images), util/; io/ (files, memory, images) is for the tools only.
add_library(bvhlab STATIC
  bvhlab/scene/scene.cpp
  bvhlab/scene/scene_family.cpp
  bvhlab/homework/build.cpp
  bvhlab/homework/build_homework.cpp
  bvhlab/homework/build_presort.cpp
  bvhlab/homework/quality.cpp
  bvhlab/homework/traverse.cpp
  bvhlab/bvh/bvh.cpp
  bvhlab/bvh/build_sah_binned.cpp
  bvhlab/bvh/build_sah_sweep.cpp
  bvhlab/bvh/build_lbvh.cpp
  bvhlab/bvh/quality.cpp
  bvhlab/bvh/wide/wide_bvh.cpp
  bvhlab/bvh/wide/traverse.cpp
  bvhlab/bvh/wide/quality.cpp
  bvhlab/bvh/packet/traverse.cpp
  bvhlab/trace/trace.cpp
)
target_include_directories(bvhlab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvhlab PUBLIC Threads::Threads)

# Files, memory and images, for the tools; images need OpenImageIO, the benchmarks do not.
add_library(bvhlab_io STATIC
  bvhlab/io/atomic_file.cpp
  bvhlab/io/image.cpp
  bvhlab/io/memory.cpp
  bvhlab/io/tuned.cpp
)
target_link_libraries(bvhlab_io PUBLIC bvhlab PkgConfig::OIIO)
target_compile_definitions(bvhlab_io PRIVATE BVHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB_RECURSE BVHLAB_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bvhlab/*_test.cpp)
add_executable(bvhlab_tests ${BVHLAB_TESTS})
target_link_libraries(bvhlab_tests PRIVATE bvhlab_io GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(bvhlab_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(bench)
add_subdirectory(embree)

add_executable(bvhlab-render tools/bvhlab_render.cpp tools/accel.cpp tools/options.cpp
               tools/render_request.cpp)
target_link_libraries(bvhlab-render PRIVATE bvhlab_io bvhlab_embree)
