// Hybrid SAH: binned SAH (bins.h, Wald 2007) at the nodes of kSweepBelow primitives or more,
// where bins of many primitives each approximate the exact costs closely, and the full sweep SAH
// (sweep_splitter.h) below. A large node's primitives come from memory, not cache: binning reads
// them three times (the centroids' box, the bins, the partition) and writes them once (to their
// sides, in the other of two buffers), where the sweep reads them six times and partitions its two
// other orders too. The sweep's three sorted orders are made run by run, as a binned split reaches
// a run below kSweepBelow, in cache, instead of three sorts of the whole.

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
// Every leaf is then swept, so its references were renamed (HybridSplitter::id).
static_assert(BvhConfig::kMaxLeafSize < kSweepBelow);

/* Every run below kSweepBelow that reaches split() has its three orders sorted, and every larger
   one has its primitives in orders[0] or in the scratch, as in_scratch[begin] says: a binned
   split partitions from the one into the other, with no copy back, and sorts each small child it
   makes; the sweep's split keeps its children's orders sorted.
   A sorted run's references are renamed by their positions, their indices kept in `original`:
   the sweep marks each reference's side in on_left by name, and a run's names then lie in its own
   few KiB of on_left rather than all over it (at 10^6 on two threads, 97 ms a build instead of
   102 in a probe). Only sorted runs are swept, so no two threads mark the same name. */
struct HybridSplitter {
  SweepSplitter sweep;
  Buffer<uint8_t> in_scratch;  // by a large node's first position
  Buffer<uint32_t> original;   // a sorted reference's index, by its name

  Aabb bounds(int threads) const { return sweep.bounds(threads); }
  uint32_t id(std::size_t i) const { return original[sweep.id(i)]; }

  PrimRef* refs(uint32_t begin, bool scratch) {
    return (scratch ? sweep.scratch[0] : sweep.orders[0]).data() + begin;
  }

  /* A binned node of at least SweepSplitter::kParallelSweep primitives on several threads is cut
     in two halves, a thread each: the halves' centroid boxes and bins are merged (mins, maxes and
     counts, the one thread's), and each half's sides are written at their places from the
     halves' counts. Stable, as on one thread: the same tree on any count. */
  Split split(uint32_t begin, uint32_t end, bool median, int threads) {
    const uint32_t n = end - begin;
    // Swept nodes are below SweepSplitter::kParallelSweep: one thread, no second scratch.
    if (n < kSweepBelow) return sweep.split(begin, end, median, 1);
    const bool from_scratch = in_scratch[begin] != 0;
    if (!median) {
      const bool parallel = threads > 1 && n >= SweepSplitter::kParallelSweep;
      const uint32_t half = parallel ? n / 2 : n;
      const PrimRef* from = refs(begin, from_scratch);
      const std::array<std::span<const PrimRef>, 2> part{
          std::span<const PrimRef>(from, half), std::span<const PrimRef>(from + half, n - half)};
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
        const std::array<uint32_t, 2> left_at{0, first_left},
            right_at{s->left_count, s->left_count + half - first_left};
        PrimRef* to = refs(begin, !from_scratch);
        each([&](int h) { partition(part[h], all, *s, to, left_at[h], right_at[h]); });
        const uint32_t mid = begin + s->left_count;
        children_made(begin, mid, end, !from_scratch);
        return {mid, s->left.aabb(), s->right.aabb()};
      }
    }
    return median_split(begin, end, from_scratch);
  }

  /* The object median on the axis where the centroids extend furthest (the lower axis on a tie),
     ties broken by index: where the depth bound asks for it, or where no axis has extent. Rare,
     so on one thread; the children stay where the node was. */
  Split median_split(uint32_t begin, uint32_t end, bool from_scratch) {
    const std::span<PrimRef> run(refs(begin, from_scratch), end - begin);
    const Box4 c = centroid2_box(run);
    int axis = 1;
    for (int a = 2; a <= 3; ++a)
      if (lane(c.hi, a) - lane(c.lo, a) > lane(c.hi, axis) - lane(c.lo, axis)) axis = a;
    const auto before = [axis](const PrimRef& x, const PrimRef& y) {
      const float cx = lane(x.centroid2(), axis), cy = lane(y.centroid2(), axis);
      return cx < cy || (cx == cy && x.id() < y.id());
    };
    const std::size_t half = run.size() / 2;
    std::nth_element(run.begin(), run.begin() + std::ptrdiff_t(half), run.end(), before);
    Box4 left, right;
    for (std::size_t i = 0; i < run.size(); ++i) (i < half ? left : right).grow(run[i]);
    const uint32_t mid = begin + uint32_t(half);
    children_made(begin, mid, end, from_scratch);
    return {mid, left.aabb(), right.aabb()};
  }

  /* Records where the children [begin, mid) and [mid, end) lie and sorts the small ones. */
  void children_made(uint32_t begin, uint32_t mid, uint32_t end, bool in_the_scratch) {
    in_scratch[begin] = in_scratch[mid] = in_the_scratch;
    if (mid - begin < kSweepBelow) sort(begin, mid);
    if (end - mid < kSweepBelow) sort(mid, end);
  }

  /* Stably into `out`, the left side from left_at and the right from right_at, a store a
     reference at a place chosen without a branch (the side is as unpredictable as a coin). */
  static void partition(std::span<const PrimRef> part, const CentroidBins& grid,
                        const BinnedSplit& s, PrimRef* out, uint32_t left_at, uint32_t right_at) {
    for (const PrimRef& r : part) {
      const uint32_t is_left = grid.is_left(r, s);
      const uint32_t at = right_at + ((left_at - right_at) & (0 - is_left));
      out[at] = r;
      left_at += is_left;
      right_at += 1 - is_left;
    }
  }

  /* The three orders of the run [begin, end), its references renamed, sorted from the scratch,
     where they are first copied if they lie in orders[0]. */
  void sort(uint32_t begin, uint32_t end) {
    const std::span<PrimRef> run(refs(begin, true), end - begin);
    const PrimRef* from = refs(begin, in_scratch[begin] != 0);
    for (uint32_t i = 0; i < run.size(); ++i) {
      PrimRef r = from[i];
      original[begin + i] = r.id();
      r.set_id(begin + i);
      run[i] = r;
    }
    for (int a = 0; a < 3; ++a)
      sort_refs(run, a, std::span<PrimRef>(sweep.orders[a].data() + begin, end - begin));
  }
};

}  // namespace

Bvh build_sah_hybrid(std::span<const Aabb> boxes, const BvhConfig& config) {
  const std::size_t n = boxes.size();
  HybridSplitter splitter{SweepSplitter(n), Buffer<uint8_t>(n), Buffer<uint32_t>(n)};
  for (Buffer<PrimRef>& order : splitter.sweep.orders) order = Buffer<PrimRef>(n);
  parallel_for(n, config.threads, [&](std::size_t i) {
    splitter.sweep.orders[0][i] = PrimRef(boxes[i], uint32_t(i));
  });
  if (n > 0) {
    splitter.in_scratch[0] = 0;
    if (n < kSweepBelow) splitter.sort(0, uint32_t(n));
  }
  return build_top_down(uint32_t(n), config, splitter);
}

}  // namespace bvhlab
