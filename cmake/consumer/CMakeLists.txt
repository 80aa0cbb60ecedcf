# Another project using the installed bvhlab package: the installed_package_builds_a_consumer
# test builds it against a fresh install.
cmake_minimum_required(VERSION 3.25)
project(bvhlab_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(bvhlab 0.1 REQUIRED CONFIG)
add_executable(bvhlab_consumer consumer.cpp)
target_link_libraries(bvhlab_consumer PRIVATE bvhlab::traversals)

# The usage requirement that keeps every copy of the kernels bit for bit alike.
get_target_property(options bvhlab::bvhlab INTERFACE_COMPILE_OPTIONS)
if(NOT "-ffp-contract=off" IN_LIST options)
  message(FATAL_ERROR "bvhlab::bvhlab does not require -ffp-contract=off (has: ${options})")
endif()
