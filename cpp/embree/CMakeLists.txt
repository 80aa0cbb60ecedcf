# Intel Embree 3 (Debian's libembree-dev) as a baseline over the same spheres and rays.
find_package(embree 3 REQUIRED)

add_library(bvhlab_embree STATIC embree_device.cpp embree_spheres.cpp embree_stats.cpp
  stdout_capture.cpp)
target_include_directories(bvhlab_embree PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(bvhlab_embree PUBLIC bvhlab embree)

file(GLOB EMBREE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(embree_tests ${EMBREE_TESTS})
target_link_libraries(embree_tests PRIVATE bvhlab_embree GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(embree_tests DISCOVERY_TIMEOUT 60)
