#pragma once
// What a binary was built from: bvhlab's version, and its commit ("<sha>", "<sha>-dirty" when the
// code had uncommitted changes, "unknown" outside git), written at build time by
// cmake/write_commit.cmake.

#include <string_view>

namespace bvhlab::cli {

std::string_view build_version();
std::string_view build_commit();

}  // namespace bvhlab::cli
