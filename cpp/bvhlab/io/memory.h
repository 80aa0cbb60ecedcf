#pragma once
// What a run costs in memory: an estimate checked before allocating, and the peak measured after.

#include <cstdint>
#include <optional>

namespace bvhlab {

/* What the homework's tree costs a sphere when rendering: its slot and its sphere in leaf order
   (the scene is made on the fly, never held whole). */
inline constexpr uint64_t kCompleteTreeBytesPerSphere = 44;

/* Bytes that tracing n spheres at width x height needs, for a structure of that cost a sphere. */
uint64_t estimate_render_bytes(uint64_t n, uint64_t bytes_per_sphere, int width, int height,
                               bool counted);

/* MemAvailable from /proc/meminfo, if readable. */
std::optional<uint64_t> available_memory_bytes();

/* The process's peak resident set (VmHWM), if readable. */
std::optional<uint64_t> peak_rss_bytes();

/* The process's resident set now (VmRSS): taken at start, it is what the shared libraries
   cost before any work (about 120 MiB with OpenImageIO's dependencies). */
std::optional<uint64_t> current_rss_bytes();

}  // namespace bvhlab
