#include "bvhlab/trace/sorted.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "bvhlab/util/buffer.h"
#include "bvhlab/util/parallel.h"

namespace bvhlab {

namespace {

constexpr int kCellBits = 10;  // an axis: 1024 cells, finer than the spheres of 10^6 to 10^8
constexpr float kCells = float(1 << kCellBits);
constexpr int kKeyBits = 3 * kCellBits + 3;
constexpr int kIndexBits = 64 - kKeyBits;  // a piece's ray index below its key in one word
constexpr int kDigitBits = 11;             // three passes cover the key
constexpr int kPasses = (kKeyBits + kDigitBits - 1) / kDigitBits;
/* Rays sorted together: a piece is sorted on its own, over its own bounds, so that the threads
   can share the sort; fixed, so that the order, and any-hit's choice of sphere with it, do not
   depend on the thread count. 2^16 rays: a sixteenth of a 512x512 image's at 4 rays a pixel,
   so both threads have pieces to sort. */
constexpr std::size_t kPiece = std::size_t{1} << 16;
static_assert(kPiece <= std::size_t{1} << kIndexBits);

/* Bits 0-9 of v spread to every third bit (bit i to bit 3i). */
uint64_t spread3(uint32_t v) {
  uint64_t x = v & 0x3ff;
  x = (x | x << 16) & 0x30000ff;
  x = (x | x << 8) & 0x300f00f;
  x = (x | x << 4) & 0x30c30c3;
  x = (x | x << 2) & 0x9249249;
  return x;
}

/* The cell of coordinate v in [lo, lo + kCells / scale), clamped; NaN to cell 0. */
uint32_t cell(float v, float lo, float scale) {
  const float c = (v - lo) * scale;
  if (!(c >= 0.0f)) return 0;
  return c >= kCells - 1.0f ? uint32_t(kCells - 1.0f) : uint32_t(c);
}

/* The bounds of a piece's finite origins, as (lo, scale); scale 0 on an axis with no extent. */
std::pair<Vec3, Vec3> origin_bounds(std::span<const Ray> rays) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  for (const Ray& r : rays)
    for (int a = 0; a < 3; ++a)
      if (std::isfinite(r.origin[a]))
        lo[a] = std::min(lo[a], r.origin[a]), hi[a] = std::max(hi[a], r.origin[a]);
  Vec3 scale{0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    const float extent = hi[a] - lo[a];
    if (extent > 0.0f && std::isfinite(extent)) scale[a] = kCells / extent;
    if (!(lo[a] <= hi[a])) lo[a] = 0.0f;  // no finite origin on this axis
  }
  return {lo, scale};
}

/* rays' keys with their indices, ascending by key and then index (LSD radix sort, stable). */
Buffer<uint64_t> sorted_keys(std::span<const Ray> rays) {
  const auto [lo, scale] = origin_bounds(rays);
  Buffer<uint64_t> keys(rays.size()), scratch(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i)
    keys[i] = coherence_key(rays[i], lo, scale) << kIndexBits | uint64_t(i);
  for (int pass = 0; pass < kPasses; ++pass) {
    const int shift = kIndexBits + pass * kDigitBits;
    std::array<std::size_t, (1 << kDigitBits) + 1> start{};
    for (const uint64_t k : keys) ++start[(k >> shift & ((1 << kDigitBits) - 1)) + 1];
    for (std::size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
    for (const uint64_t k : keys) scratch[start[k >> shift & ((1 << kDigitBits) - 1)]++] = k;
    std::swap(keys, scratch);
  }
  return keys;
}

}  // namespace

uint64_t coherence_key(const Ray& ray, Vec3 lo, Vec3 scale) {
  uint64_t octant = 0, morton = 0;
  for (int a = 0; a < 3; ++a) {
    octant |= uint64_t(std::signbit(ray.dir[a] + 0.0f)) << a;
    morton |= spread3(cell(ray.origin[a], lo[a], scale[a])) << a;
  }
  return octant << (3 * kCellBits) | morton;
}

Buffer<std::size_t> coherent_order(std::span<const Ray> rays, int threads) {
  const std::size_t n = rays.size();
  const std::size_t pieces = (n + kPiece - 1) / kPiece;
  Buffer<std::size_t> order(n);
  parallel_for_each(pieces, threads, [&](std::size_t p) {
    const std::size_t first = p * kPiece, end = std::min(n, first + kPiece);
    const Buffer<uint64_t> keys = sorted_keys(rays.subspan(first, end - first));
    constexpr uint64_t kIndex = (uint64_t{1} << kIndexBits) - 1;
    for (std::size_t i = 0; i < keys.size(); ++i)
      order[first + i] = first + std::size_t(keys[i] & kIndex);
  });
  return order;
}

void trace_sorted(TraceBatchFn trace, const TreeView& tree, std::span<const Ray> rays, Query query,
                  std::span<Hit> hits, int threads) {
  const Buffer<std::size_t> order = coherent_order(rays, threads);
  Buffer<Ray> sorted(rays.size());
  Buffer<Hit> sorted_hits(rays.size());
  parallel_for(rays.size(), threads, [&](std::size_t i) { sorted[i] = rays[order[i]]; });
  trace(tree, sorted, query, sorted_hits, threads);
  parallel_for(rays.size(), threads, [&](std::size_t i) { hits[order[i]] = sorted_hits[i]; });
}

void count_sorted(CountBatchFn count, const TreeView& tree, std::span<const Ray> rays, Query query,
                  std::span<Hit> hits, std::span<TraversalStats> stats, int threads) {
  const Buffer<std::size_t> order = coherent_order(rays, threads);
  Buffer<Ray> sorted(rays.size());
  Buffer<Hit> sorted_hits(rays.size());
  Buffer<TraversalStats> sorted_stats(rays.size());
  parallel_for(rays.size(), threads, [&](std::size_t i) { sorted[i] = rays[order[i]]; });
  count(tree, sorted, query, sorted_hits, sorted_stats, threads);
  parallel_for(rays.size(), threads, [&](std::size_t i) {
    hits[order[i]] = sorted_hits[i];
    stats[order[i]] = sorted_stats[i];
  });
}

}  // namespace bvhlab
