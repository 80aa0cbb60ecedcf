#include "bvhlab/io/atomic_file.h"

#include <unistd.h>

#include <system_error>

namespace bvhlab {

std::string write_atomically(const std::filesystem::path& path,
                             const std::function<bool(const std::filesystem::path&)>& write) {
  namespace fs = std::filesystem;
  // Same directory, so the rename stays on one file system; same extension, for format sniffing.
  std::string name = ".";
  name += path.stem().string();
  name += ".tmp" + std::to_string(getpid());
  name += path.extension().string();
  fs::path temporary = path;
  temporary.replace_filename(name);
  bool ok = false;
  try {
    ok = write(temporary);
  } catch (...) {
    ok = false;
  }
  std::error_code ec;
  if (!ok) {
    fs::remove(temporary, ec);
    return "cannot write " + path.string();
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    return "cannot write " + path.string() + ": " + ec.message();
  }
  return {};
}

}  // namespace bvhlab
