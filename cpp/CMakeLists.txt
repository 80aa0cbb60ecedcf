# The library: one concept a file in bvhlab/, each test beside its file.
set(BVHLAB_SOURCES
  bvhlab/build.cpp
  bvhlab/build_homework.cpp
  bvhlab/scene.cpp
  bvhlab/trace.cpp
  bvhlab/traverse.cpp
)
add_library(bvhlab STATIC ${BVHLAB_SOURCES})
target_include_directories(bvhlab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bvhlab PUBLIC Threads::Threads)

file(GLOB BVHLAB_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bvhlab/*_test.cpp)
add_executable(bvhlab_tests ${BVHLAB_TESTS})
target_link_libraries(bvhlab_tests PRIVATE bvhlab GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(bvhlab_tests DISCOVERY_TIMEOUT 60)
