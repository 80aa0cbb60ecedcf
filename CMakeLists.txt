cmake_minimum_required(VERSION 3.25)
project(bvhlab VERSION 0.1.0 LANGUAGES CXX)

option(BVHLAB_WITH_EMBREE "Build the Intel Embree 3 baseline: cpp/embree/, bench_embree, --embree" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
# Debian 12's OpenImageIO CMake config names paths that do not exist; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
if(BVHLAB_WITH_EMBREE)
  find_package(embree 3 REQUIRED)
endif()

# What every target of this project, and none of its users, compiles with: warnings, and whether
# Embree is built. Linked PRIVATE as $<BUILD_INTERFACE:...>, so the installed package lacks it.
add_library(bvhlab_project_options INTERFACE)
target_compile_options(bvhlab_project_options INTERFACE -Wall -Wextra)
target_compile_definitions(bvhlab_project_options INTERFACE
  BVHLAB_WITH_EMBREE=$<BOOL:${BVHLAB_WITH_EMBREE}>)
# Links `target` (PRIVATE) with the project's own options.
function(bvhlab_own_target target)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:bvhlab_project_options>)
endfunction()

enable_testing()
add_subdirectory(cpp)
add_subdirectory(experiments)
include(cmake/install.cmake)
