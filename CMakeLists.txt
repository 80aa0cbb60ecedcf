cmake_minimum_required(VERSION 3.25)
project(bvhlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(PkgConfig REQUIRED)
# Debian 12's OpenImageIO CMake config names paths that do not exist; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

# No fused multiply-add unless written: the SIMD kernels reproduce the scalar code bit for bit,
# which holds only if the compiler does not contract that code differently in each build.
add_compile_options(-Wall -Wextra -ffp-contract=off)

enable_testing()
add_subdirectory(cpp)
add_subdirectory(experiments)
