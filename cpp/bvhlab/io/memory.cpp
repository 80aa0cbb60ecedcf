#include "bvhlab/io/memory.h"

#include <fstream>
#include <string>

#include "bvhlab/geom/hit.h"

namespace bvhlab {

namespace {

/* The value in kB of the line "key: value kB" of a /proc file, in bytes. */
std::optional<uint64_t> proc_field_bytes(const char* path, const std::string& key) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return std::stoull(line.substr(key.size())) * 1024;
  return std::nullopt;
}

}  // namespace

uint64_t estimate_render_bytes(uint64_t n, uint64_t bytes_per_sphere, int width, int height,
                               bool counted) {
  const uint64_t pixels = uint64_t(width) * uint64_t(height);
  const uint64_t per_pixel = sizeof(Hit) + (counted ? sizeof(TraversalStats) + 4 : 0) + 4;
  return n * bytes_per_sphere + pixels * per_pixel;
}

std::optional<uint64_t> available_memory_bytes() {
  return proc_field_bytes("/proc/meminfo", "MemAvailable:");
}

std::optional<uint64_t> peak_rss_bytes() {
  return proc_field_bytes("/proc/self/status", "VmHWM:");
}

std::optional<uint64_t> current_rss_bytes() {
  return proc_field_bytes("/proc/self/status", "VmRSS:");
}

}  // namespace bvhlab
