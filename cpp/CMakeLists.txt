# The library, by role: geom/ (rays, spheres, boxes, box tests, the double-precision reference),
# scene/, homework/ (the homework's implicit tree), bvh/ (explicit BVHs, wide/ and packet/),
# pkd/ (the P-k-d tree: the spheres as the tree's nodes), trace/ (images), util/; io/ (files,
# memory, images) is for the tools only.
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
  bvhlab/bvh/build_sah_hybrid.cpp
  bvhlab/bvh/sorted_refs.cpp
  bvhlab/bvh/build_lbvh.cpp
  bvhlab/bvh/build_homework_bvh.cpp
  bvhlab/bvh/quality.cpp
  bvhlab/bvh/wide/wide_bvh.cpp
  bvhlab/bvh/wide/traverse.cpp
  bvhlab/bvh/wide/quality.cpp
  bvhlab/bvh/packet/traverse.cpp
  bvhlab/pkd/block_traverse.cpp
  bvhlab/pkd/build.cpp
  bvhlab/pkd/packet_traverse.cpp
  bvhlab/trace/trace.cpp
  bvhlab/trace/diffuse.cpp
  bvhlab/trace/sorted.cpp
  bvhlab/trace/frame_diff.cpp
  bvhlab/util/page_pool.cpp
)
target_include_directories(bvhlab PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bvhlab PUBLIC Threads::Threads)
# No fused multiply-add unless written: the SIMD kernels reproduce the scalar code bit for bit,
# which holds only if the compiler contracts no copy of that code differently, in this project or
# in one that includes the headers.
target_compile_options(bvhlab PUBLIC -ffp-contract=off)
bvhlab_own_target(bvhlab)

# Files, memory and images, for the tools; images need OpenImageIO, the benchmarks do not.
add_library(bvhlab_io STATIC
  bvhlab/io/atomic_file.cpp
  bvhlab/io/file_sink.cpp
  bvhlab/io/image.cpp
  bvhlab/io/json_reader.cpp
  bvhlab/io/memory.cpp
  bvhlab/io/temp_files.cpp
  bvhlab/io/tuned.cpp
)
set_target_properties(bvhlab_io PROPERTIES EXPORT_NAME io)
target_link_libraries(bvhlab_io PUBLIC bvhlab PRIVATE PkgConfig::OIIO)
target_compile_definitions(bvhlab_io PRIVATE BVHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bvhlab_own_target(bvhlab_io)

file(GLOB_RECURSE BVHLAB_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bvhlab/*_test.cpp)
add_executable(bvhlab_tests ${BVHLAB_TESTS})
target_link_libraries(bvhlab_tests PRIVATE bvhlab_io bvhlab_traversals GTest::gtest_main)
bvhlab_own_target(bvhlab_tests)
include(GoogleTest)
gtest_discover_tests(bvhlab_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(cli)
add_subdirectory(bench)
if(BVHLAB_WITH_EMBREE)
  add_subdirectory(embree)
endif()

# The one table of traversals, every tree kind's, with Embree's lines where Embree is built.
add_library(bvhlab_traversals STATIC bvhlab/trace/traversals.cpp bvhlab/trace/registries.cpp)
set_target_properties(bvhlab_traversals PROPERTIES EXPORT_NAME traversals)
target_link_libraries(bvhlab_traversals PUBLIC bvhlab)
# Not $<TARGET_NAME_IF_EXISTS:>: the exported package would keep that expression unresolved.
if(BVHLAB_WITH_EMBREE)
  target_link_libraries(bvhlab_traversals PUBLIC bvhlab_embree)
endif()
bvhlab_own_target(bvhlab_traversals)

add_executable(bvhlab-render tools/bvhlab_render.cpp tools/accel.cpp tools/render_request.cpp
               tools/render_memory.cpp
               tools/secondary_request.cpp tools/secondary_trace.cpp)
target_link_libraries(bvhlab-render PRIVATE bvhlab_io bvhlab_traversals bvhlab_cli bvhlab_build_info
                      $<TARGET_NAME_IF_EXISTS:bvhlab_embree>)
bvhlab_own_target(bvhlab-render)
