# Intel Embree 3 (Debian's libembree-dev) as a baseline over the same spheres and rays; built
# only with BVHLAB_WITH_EMBREE.
add_library(bvhlab_embree STATIC embree_device.cpp embree_spheres.cpp embree_stats.cpp
  stdout_capture.cpp)
target_include_directories(bvhlab_embree PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(bvhlab_embree PROPERTIES EXPORT_NAME embree)
target_link_libraries(bvhlab_embree PUBLIC bvhlab embree)
bvhlab_own_target(bvhlab_embree)

file(GLOB EMBREE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(embree_tests ${EMBREE_TESTS})
target_link_libraries(embree_tests PRIVATE bvhlab_embree bvhlab_traversals GTest::gtest_main)
bvhlab_own_target(embree_tests)
include(GoogleTest)
gtest_discover_tests(embree_tests DISCOVERY_TIMEOUT 60)
