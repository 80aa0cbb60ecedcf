# The library: one concept a file in bvhlab/, each test beside its file.
add_library(bvhlab STATIC
  bvhlab/atomic_file.cpp
  bvhlab/build.cpp
  bvhlab/build_homework.cpp
  bvhlab/build_presort.cpp
  bvhlab/bvh.cpp
  bvhlab/build_sah_binned.cpp
  bvhlab/build_sah_sweep.cpp
  bvhlab/build_lbvh.cpp
  bvhlab/wide_bvh.cpp
  bvhlab/traverse_wide.cpp
  bvhlab/traverse_packet.cpp
  bvhlab/quality_bvh.cpp
  bvhlab/quality_wide.cpp
  bvhlab/memory.cpp
  bvhlab/quality.cpp
  bvhlab/scene.cpp
  bvhlab/scene_family.cpp
  bvhlab/trace.cpp
  bvhlab/traverse.cpp
  bvhlab/tuned.cpp
)
target_include_directories(bvhlab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvhlab PUBLIC Threads::Threads)
target_compile_definitions(bvhlab PRIVATE BVHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Images need OpenImageIO; the benchmarks do not.
add_library(bvhlab_image STATIC bvhlab/image.cpp)
target_link_libraries(bvhlab_image PUBLIC bvhlab PkgConfig::OIIO)

file(GLOB BVHLAB_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bvhlab/*_test.cpp)
add_executable(bvhlab_tests ${BVHLAB_TESTS})
target_link_libraries(bvhlab_tests PRIVATE bvhlab_image GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(bvhlab_tests DISCOVERY_TIMEOUT 60)


add_subdirectory(bench)
add_subdirectory(embree)

add_executable(bvhlab-render tools/bvhlab_render.cpp tools/accel.cpp tools/options.cpp
               tools/render_request.cpp)
target_link_libraries(bvhlab-render PRIVATE bvhlab_image bvhlab_embree)
