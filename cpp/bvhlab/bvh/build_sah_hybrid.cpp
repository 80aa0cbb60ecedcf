// Hybrid SAH: binned SAH (bins.h, Wald 2007) at the nodes of kSweepBelow primitives or more,
// where bins of many primitives each approximate the exact costs closely, and the full sweep SAH
// (sweep_splitter.h) below. A large node's primitives come from memory, not cache: binning reads
// them three times (the centroids' box, the bins, the partition) and writes them twice (to their
// sides and back), where the sweep reads them six times and partitions its two other orders too.
// The sweep's three sorted orders are made run by run, as a binned split reaches a run below
// kSweepBelow, in cache, instead of three sorts of the whole.

#include <algorithm>
#include <array>
#include <optional>
#include <span>

#include "bvhlab/bvh/bins.h"
#include "bvhlab/bvh/bvh_top_down.h"
#include "bvhlab/bvh/sorted_refs.h"
#include "bvhlab/bvh/sweep_splitter.h"
#include "bvhlab/util/parallel.h"

namespace bvhlab {

namespace {

/* A node of fewer primitives is swept; larger ones are binned, kBins bins an axis. In a probe at
   10^6 on one thread, 2^10, 2^12 and 2^14 built alike within this host's noise, with SAH costs
   (Embree's model) of 118.13, 118.05 and 118.04; the exact sweep's is 118.01. */
constexpr uint32_t kSweepBelow = 1 << 12;
constexpr uint32_t kBins = BvhConfig::kMaxBins;

/* Every run below kSweepBelow that reaches split() has its three orders sorted, and every larger
   one has its primitives in orders[0]: the binned split sorts each small child it makes, and the
   sweep's split keeps its children's orders sorted. */
struct HybridSplitter {
  SweepSplitter sweep;

  Aabb bounds(int threads) const { return sweep.bounds(threads); }
  uint32_t id(std::size_t i) const { return sweep.id(i); }

  /* A binned node of at least SweepSplitter::kParallelSweep primitives on several threads is cut
     in two halves, a thread each: the halves' centroid boxes and bins are merged (mins, maxes and
     counts, the one thread's), and each half's sides are written at their places from the
     halves' counts. Stable, as on one thread: the same tree on any count. */
  Split split(uint32_t begin, uint32_t end, bool median, int threads) {
    const uint32_t n = end - begin;
    // Swept nodes are below SweepSplitter::kParallelSweep: one thread, no second scratch.
    if (n < kSweepBelow) return sweep.split(begin, end, median, 1);
    if (!median) {
      const bool parallel = threads > 1 && n >= SweepSplitter::kParallelSweep;
      const uint32_t half = parallel ? begin + n / 2 : end;
      const std::array<std::span<PrimRef>, 2> part{
          std::span<PrimRef>(sweep.orders[0].data() + begin, half - begin),
          std::span<PrimRef>(sweep.orders[0].data() + half, end - half)};
      const auto each = [&](auto&& f) {
        if (parallel) {
          run_both([&] { f(0); }, [&] { f(1); });
        } else {
          f(0);
        }
      };
      std::array<Box4, 2> centroids;
      each([&](int h) { centroids[h] = centroid2_box(part[h]); });
      centroids[0].grow(centroids[1]);
      std::array<CentroidBins, 2> bins{CentroidBins(centroids[0], kBins),
                                       CentroidBins(centroids[0], kBins)};
      each([&](int h) { bins[h].add(part[h]); });
      CentroidBins all = bins[0];
      all.add(bins[1]);
      if (const std::optional<BinnedSplit> s = all.cheapest(n)) {
        const uint32_t first_left = bins[0].left_count(*s);
        const std::array<uint32_t, 2> left_at{begin, begin + first_left},
            right_at{begin + s->left_count,
                     begin + s->left_count + uint32_t(part[0].size()) - first_left};
        each([&](int h) { partition(part[h], all, *s, left_at[h], right_at[h]); });
        each([&](int h) {
          std::copy_n(sweep.scratch[0].begin() + (part[h].data() - sweep.orders[0].data()),
                      part[h].size(), part[h].begin());
        });
        const uint32_t mid = begin + s->left_count;
        if (mid - begin < kSweepBelow) sort(begin, mid);
        if (end - mid < kSweepBelow) sort(mid, end);
        return {mid, s->left.aabb(), s->right.aabb()};
      }
    }
    // The sweep's median split, or its split where no axis has extent: rare, so on one thread
    // too.
    sort(begin, end);
    return sweep.split(begin, end, median, 1);
  }

  /* Stably into the scratch, the left side from left_at and the right from right_at, a store a
     reference at a place chosen without a branch (the side is as unpredictable as a coin). */
  void partition(std::span<const PrimRef> part, const CentroidBins& grid, const BinnedSplit& s,
                 uint32_t left_at, uint32_t right_at) {
    PrimRef* out = sweep.scratch[0].data();
    for (const PrimRef& r : part) {
      const uint32_t is_left = grid.is_left(r, s);
      const uint32_t at = right_at + ((left_at - right_at) & (0 - is_left));
      out[at] = r;
      left_at += is_left;
      right_at += 1 - is_left;
    }
  }

  /* The three orders of orders[0][begin, end). */
  void sort(uint32_t begin, uint32_t end) {
    const std::span<PrimRef> run(sweep.scratch[0].data() + begin, end - begin);
    std::copy(sweep.orders[0].begin() + begin, sweep.orders[0].begin() + end, run.begin());
    for (int a = 0; a < 3; ++a)
      sort_refs(run, a, std::span<PrimRef>(sweep.orders[a].data() + begin, end - begin));
  }
};

}  // namespace

Bvh build_sah_hybrid(std::span<const Aabb> boxes, const BvhConfig& config) {
  const std::size_t n = boxes.size();
  HybridSplitter splitter{SweepSplitter(n)};
  for (Buffer<PrimRef>& order : splitter.sweep.orders) order = Buffer<PrimRef>(n);
  parallel_for(n, config.threads, [&](std::size_t i) {
    splitter.sweep.orders[0][i] = PrimRef(boxes[i], uint32_t(i));
  });
  if (n < kSweepBelow) splitter.sort(0, uint32_t(n));
  return build_top_down(uint32_t(n), config, splitter);
}

}  // namespace bvhlab
