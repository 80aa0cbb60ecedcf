# The command line every program shares (bvhlab-render's, the experiments'): options through
# CLI11, help wrapped at 80 columns, the exit codes.
add_library(bvhlab_cli STATIC help_formatter.cpp options.cpp)
target_include_directories(bvhlab_cli PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(bvhlab_cli PUBLIC CLI11::CLI11)
bvhlab_own_target(bvhlab_cli)

add_executable(cli_tests exit_code_test.cpp options_test.cpp)
target_link_libraries(cli_tests PRIVATE bvhlab_cli GTest::gtest_main)
bvhlab_own_target(cli_tests)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

# The commit a binary was built from, for its --version and its reports. The header is refreshed
# on every build and rewritten only when the commit changed, so only binaries linking this
# library relink then (the experiment binaries do not: a relinked one is measured again).
set(commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/bvhlab_git_commit.h)
add_custom_target(bvhlab_git_commit_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${commit_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_commit.cmake
  BYPRODUCTS ${commit_header}
  VERBATIM)
add_library(bvhlab_build_info STATIC build_info.cpp)
target_include_directories(bvhlab_build_info PUBLIC ${PROJECT_SOURCE_DIR}/cpp
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(bvhlab_build_info PRIVATE BVHLAB_VERSION="${PROJECT_VERSION}")
add_dependencies(bvhlab_build_info bvhlab_git_commit_header)
bvhlab_own_target(bvhlab_build_info)
