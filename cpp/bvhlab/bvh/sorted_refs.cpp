#include "bvhlab/bvh/sorted_refs.h"

#include <algorithm>
#include <array>
#include <bit>
#include <utility>
#include <vector>

#include "bvhlab/util/parallel.h"

namespace bvhlab {

namespace {

/* A float's bits as an unsigned key in the float's order (-0 taken as +0). */
uint32_t sortable(float f) {
  const uint32_t u = std::bit_cast<uint32_t>(f + 0.0f);
  return (u & 0x80000000u) != 0 ? ~u : u | 0x80000000u;
}

/* Each chunk of a sort on several threads holds at least this many primitives. */
constexpr std::size_t kSortGrain = 1 << 14;
/* How far ahead the gather of the sorted boxes asks for a box: their order is random, so the
   hardware cannot guess it (at 10^6 the one-thread build took 311 ms instead of 325 in a probe). */
constexpr std::size_t kGatherAhead = 32;

}  // namespace

/* An LSD radix sort of (key, index) pairs, 11 bits of the key a pass, in the two buffers given. On
   several threads each pass is cut in contiguous chunks, a thread each, every chunk scattered into
   its own share of each digit's run, the shares in chunk order: stable, so the order is the same on
   any thread count. On one thread every pass's counts are taken in the first read. */
Buffer<PrimRef> sorted_by(std::span<const Aabb> boxes, int axis, Buffer<uint64_t>& a,
                          Buffer<uint64_t>& b, int threads) {
  constexpr int kBits = 11, kPasses = 3, kDigits = 1 << kBits;
  using Counts = std::array<std::size_t, kDigits>;
  const std::size_t n = boxes.size();
  const std::size_t chunks = std::clamp<std::size_t>(std::size_t(std::max(threads, 1)), 1,
                                                     std::max<std::size_t>(n / kSortGrain, 1));
  const auto digit = [](uint64_t pair, int pass) {
    return (pair >> (32 + pass * kBits)) & (kDigits - 1);
  };
  std::vector<std::array<Counts, kPasses>> start(chunks);  // start[chunk][pass][digit]
  for_each_chunk(n, chunks, [&](std::size_t begin, std::size_t end, std::size_t c) {
    for (Counts& counts : start[c]) counts.fill(0);
    for (std::size_t i = begin; i < end; ++i) {
      const uint64_t pair = uint64_t(sortable(boxes[i].lo[axis] + boxes[i].hi[axis])) << 32 | i;
      a[i] = pair;
      for (int p = 0; p < (chunks > 1 ? 1 : kPasses); ++p) ++start[c][p][digit(pair, p)];
    }
  });
  for (int p = 0; p < kPasses; ++p) {
    if (p > 0 && chunks > 1) {  // the chunks hold other pairs after the first pass
      for_each_chunk(n, chunks, [&](std::size_t begin, std::size_t end, std::size_t c) {
        Counts& counts = start[c][p];
        counts.fill(0);
        for (std::size_t i = begin; i < end; ++i) ++counts[digit(a[i], p)];
      });
    }
    std::size_t sum = 0;
    for (int d = 0; d < kDigits; ++d)
      for (std::size_t c = 0; c < chunks; ++c) sum += std::exchange(start[c][p][d], sum);
    for_each_chunk(n, chunks, [&](std::size_t begin, std::size_t end, std::size_t c) {
      Counts& next = start[c][p];
      for (std::size_t i = begin; i < end; ++i) {
        const uint64_t pair = a[i];
        b[next[digit(pair, p)]++] = pair;
      }
    });
    a.swap(b);
  }
  Buffer<PrimRef> out(n);
  for_each_chunk(n, chunks, [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t i = begin; i < end; ++i) {
      if (i + kGatherAhead < end) _mm_prefetch(&boxes[uint32_t(a[i + kGatherAhead])], _MM_HINT_T0);
      const uint32_t id = uint32_t(a[i]);
      out[i] = PrimRef(boxes[id], id);
    }
  });
  return out;
}

/* 8 bits of the key a pass, the four passes' counts taken in the first read, and a pass skipped
   where every key has the same digit (a run close in space shares its keys' high bits). */
void sort_refs(std::span<const PrimRef> run, int axis, std::span<PrimRef> out) {
  constexpr int kBits = 8, kPasses = 4, kDigits = 1 << kBits;
  const std::size_t n = run.size();
  if (n == 0) return;
  std::vector<uint64_t> a(n), b(n);
  std::array<std::array<uint32_t, kDigits>, kPasses> start{};
  for (std::size_t i = 0; i < n; ++i) {
    const uint32_t key = sortable(lane(run[i].centroid2(), axis + 1));
    a[i] = uint64_t(key) << 32 | i;
    for (int p = 0; p < kPasses; ++p) ++start[p][(key >> (p * kBits)) & (kDigits - 1)];
  }
  for (int p = 0; p < kPasses; ++p) {
    const int shift = 32 + p * kBits;
    if (start[p][(a[0] >> shift) & (kDigits - 1)] == n) continue;
    uint32_t sum = 0;
    for (uint32_t& s : start[p]) sum += std::exchange(s, sum);
    for (const uint64_t pair : a) b[start[p][(pair >> shift) & (kDigits - 1)]++] = pair;
    a.swap(b);
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = run[uint32_t(a[i])];
}

}  // namespace bvhlab
