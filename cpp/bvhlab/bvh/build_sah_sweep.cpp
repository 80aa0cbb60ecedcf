// Full sweep SAH: the primitives are sorted by centroid on each axis once, up front; at each node
// every split of each axis' order is evaluated exactly (a right-to-left sweep of the suffix
// boxes' areas, then a left-to-right one), and after the cheapest is taken the other two orders
// are partitioned stably, so all three stay sorted within every node: the exact SAH sweep that
// binning approximates (Wald 2007, section 2), O(N log N) over a balanced tree. Each order holds
// the primitives' references themselves (prim_ref.h), not indices, so that every sweep and
// partition reads memory in order. Below kMedianDepth a node is split at the object median of its
// longest centroid axis. On several threads the sorts, and the sweeps and partitions of the nodes
// above the subtrees the driver builds at once, are cut between them: the same tree on any count.

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <limits>
#include <utility>

#include "bvhlab/bvh/bvh_top_down.h"
#include "bvhlab/bvh/prim_ref.h"
#include "bvhlab/util/buffer.h"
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

/* The references of `boxes` by centroid on `axis` (0 to 2), ties in index order: an LSD radix
   sort of (key, index) pairs, 11 bits of the key a pass, in the two buffers given. On several
   threads each pass is cut in contiguous chunks, a thread each, every chunk scattered into its
   own share of each digit's run, the shares in chunk order: stable, so the order is the same on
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

/* Below this many primitives a node's sweep and partitions run on one thread. */
constexpr uint32_t kParallelSweep = 1 << 14;

/* Each axis' cheapest split of a node so far: cost and position. */
struct AxisBest {
  std::array<float, 3> cost = {std::numeric_limits<float>::infinity(),
                               std::numeric_limits<float>::infinity(),
                               std::numeric_limits<float>::infinity()};
  std::array<uint32_t, 3> mid = {0, 0, 0};
};

struct SweepSplitter {
  std::array<Buffer<PrimRef>, 3> orders;    // orders[0] is the build's order
  std::array<Buffer<float>, 3> right_cost;  // A_R n_R per axis for a split before position i
  Buffer<uint8_t> on_left;                  // by primitive
  std::array<Buffer<PrimRef>, 2> scratch;   // the second only where a node sweeps on two

  Aabb bounds(uint32_t begin, uint32_t end) const {
    Box4 box;
    for (uint32_t i = begin; i < end; ++i) box.grow(orders[0][i]);
    return box.aabb();
  }
  std::vector<uint32_t> prim_ids() const {
    std::vector<uint32_t> ids(orders[0].size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = orders[0][i].id();
    return ids;
  }

  /* Each axis' box of order[from, to). */
  std::array<Box4, 3> boxes_of(uint32_t from, uint32_t to) const {
    std::array<Box4, 3> box;
    for (uint32_t i = from; i < to; ++i)
      for (int a = 0; a < 3; ++a) box[a].grow(orders[a][i]);
    return box;
  }

  /* right_cost at every position of [from, to) of a node ending at `end`, the suffix boxes
     grown from `box` (what lies at and after `to`), right to left, and the boxes reached; the
     three axes' sweeps side by side, three independent chains of box growth. */
  std::array<Box4, 3> right_costs(uint32_t end, uint32_t from, uint32_t to,
                                  std::array<Box4, 3> box) {
    for (uint32_t i = to; i-- > from;) {
      const float count = float(end - i);
      for (int a = 0; a < 3; ++a) {
        box[a].grow(orders[a][i]);
        right_cost[a][i] = box[a].half_area() * count;
      }
    }
    return box;
  }

  /* The cheapest split before a position of [from, to) of a node beginning at `begin`, the
     prefix boxes starting from `box` (what lies before from - 1), left to right: an exact tie
     goes to the earlier position. */
  AxisBest best_splits(uint32_t begin, uint32_t from, uint32_t to, std::array<Box4, 3> box) const {
    AxisBest best;  // a copy kept in registers: the return slot's floats may alias right_cost's
    std::array<float, 3> cost = best.cost;
    std::array<uint32_t, 3> mid = best.mid;
    for (uint32_t i = from; i < to; ++i) {
      const float count = float(i - begin);
      for (int a = 0; a < 3; ++a) {
        box[a].grow(orders[a][i - 1]);
        const float c = box[a].half_area() * count + right_cost[a][i];
        if (c < cost[a]) cost[a] = c, mid[a] = i;
      }
    }
    best.cost = cost, best.mid = mid;
    return best;
  }

  /* Every split of the node's three orders. On two threads the node is cut at `cut`: each part's
     suffix (right) and prefix (left) boxes are continued from the other part's whole box, so
     every cost is the one thread's, float for float, and so is the choice. Each phase ends at a
     join: first the right part's suffix sweep beside the left part's plain box, then the left
     part's two sweeps beside the right part's one, hence the cut at a third. */
  AxisBest sweep(uint32_t begin, uint32_t end, bool parallel) {
    if (!parallel) {
      right_costs(end, begin + 1, end, {});
      return best_splits(begin, begin + 1, end, {});
    }
    const uint32_t cut = begin + (end - begin) / 3;
    std::array<Box4, 3> before_cut, from_cut;  // order[begin, cut - 1) and order[cut, end)
    run_both([&] { before_cut = boxes_of(begin, cut - 1); },
             [&] { from_cut = right_costs(end, cut, end, {}); });
    AxisBest left, right;
    run_both(
        [&] {
          right_costs(end, begin + 1, cut, from_cut);
          left = best_splits(begin, begin + 1, cut, {});
        },
        [&] { right = best_splits(begin, cut, end, before_cut); });
    for (int a = 0; a < 3; ++a)
      if (right.cost[a] < left.cost[a]) left.cost[a] = right.cost[a], left.mid[a] = right.mid[a];
    return left;
  }

  Split split(uint32_t begin, uint32_t end, bool median, int threads) {
    const bool parallel = threads > 1 && end - begin >= kParallelSweep;
    int best_axis = 0;
    uint32_t best_mid = begin + (end - begin) / 2;
    if (median) {
      float longest = -1;
      for (int a = 0; a < 3; ++a) {
        const float extent =
            lane(orders[a][end - 1].centroid2(), a + 1) - lane(orders[a][begin].centroid2(), a + 1);
        if (extent > longest) longest = extent, best_axis = a;
      }
    } else {
      // The cheapest split; an exact tie goes to the lower axis.
      const AxisBest best = sweep(begin, end, parallel);
      for (int a = 1; a < 3; ++a)
        if (best.cost[a] < best.cost[best_axis]) best_axis = a;
      if (best.cost[best_axis] < std::numeric_limits<float>::infinity())
        best_mid = best.mid[best_axis];
    }
    // The best axis is split already, being sorted; the children's boxes come from its halves.
    const Buffer<PrimRef>& o = orders[best_axis];
    // The box a local: a byte store to on_left may alias anything that lives in memory.
    const auto mark = [&](uint32_t from, uint32_t to, uint8_t side) {
      Box4 box;
      for (uint32_t i = from; i < to; ++i) on_left[o[i].id()] = side, box.grow(o[i]);
      return box;
    };
    const int other[2] = {best_axis == 0 ? 1 : 0, best_axis == 2 ? 1 : 2};
    Box4 left, right;
    if (parallel) {
      run_both([&] { left = mark(begin, best_mid, 1); }, [&] { right = mark(best_mid, end, 0); });
      run_both([&] { stable_partition(orders[other[0]], scratch[0], begin, end); },
               [&] { stable_partition(orders[other[1]], scratch[1], begin, end); });
    } else {
      left = mark(begin, best_mid, 1);
      right = mark(best_mid, end, 0);
      for (const int a : other) stable_partition(orders[a], scratch[0], begin, end);
    }
    return {best_mid, left.aabb(), right.aabb()};
  }

  /* Without a branch on the side, which is as unpredictable as a coin: each reference is
     written to both places and only one cursor moves. o[left] is free to overwrite, as left <= i.
     The spare's [begin, end) is its own, for a subtree built on another thread; the other order
     partitioned at once has the other spare. */
  void stable_partition(Buffer<PrimRef>& o, Buffer<PrimRef>& spare, uint32_t begin,
                        uint32_t end) const {
    uint32_t left = begin, right = 0;
    for (uint32_t i = begin; i < end; ++i) {
      const PrimRef r = o[i];
      const uint32_t is_left = on_left[r.id()];
      o[left] = r;
      spare[begin + right] = r;
      left += is_left;
      right += 1 - is_left;
    }
    std::memcpy(o.data() + left, spare.data() + begin, sizeof(PrimRef) * right);
  }
};

}  // namespace

Bvh build_sah_sweep(std::span<const Aabb> boxes, const BvhConfig& config) {
  const std::size_t n = boxes.size();
  SweepSplitter splitter{{},
                         {Buffer<float>(n), Buffer<float>(n), Buffer<float>(n)},
                         Buffer<uint8_t>(n),
                         {Buffer<PrimRef>(n), Buffer<PrimRef>()}};
  {
    Buffer<uint64_t> a(n), b(n);
    for (int axis = 0; axis < 3; ++axis)
      splitter.orders[axis] = sorted_by(boxes, axis, a, b, config.threads);
  }
  // After the sort's buffers are gone, so that it adds to the peak only what it must.
  if (config.threads > 1 && n >= kParallelSweep) splitter.scratch[1] = Buffer<PrimRef>(n);
  return build_top_down(uint32_t(n), config, splitter);
}

}  // namespace bvhlab
