#pragma once
// Writing a file so that readers see the old one or the whole new one, never half of either:
// write beside it under a temporary name, then rename over it.

#include <filesystem>
#include <functional>
#include <string>

namespace bvhlab {

/* Calls write(temporary_path), then renames it to `path`. If write returns false or throws, the
   temporary is removed and `path` left as it was. Returns an error message, empty on success. */
std::string write_atomically(const std::filesystem::path& path,
                             const std::function<bool(const std::filesystem::path&)>& write);

}  // namespace bvhlab
