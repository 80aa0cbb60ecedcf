#pragma once
// The full sweep SAH's splitter for build_top_down (bvh_top_down.h): the node's references in
// three orders, each sorted by centroid on its axis; every split of each order is evaluated
// exactly (a right-to-left sweep of the suffix boxes' areas, then a left-to-right one), and after
// the cheapest is taken the other two orders are partitioned stably, so all three stay sorted
// within every node: the exact SAH sweep that binning approximates (Wald 2007, section 2). Each
// order holds the references themselves (prim_ref.h), not indices, so that every sweep and
// partition reads memory in order. On several threads the sweeps and partitions of the nodes
// above the subtrees the driver builds at once are cut between them: the same tree on any count.

#include <array>
#include <cstring>
#include <limits>
#include <vector>

#include "bvhlab/bvh/bvh_top_down.h"
#include "bvhlab/bvh/prim_ref.h"
#include "bvhlab/util/buffer.h"
#include "bvhlab/util/parallel.h"

namespace bvhlab {

struct SweepSplitter {
  /* Below this many primitives a node's sweep and partitions run on one thread. */
  static constexpr uint32_t kParallelSweep = 1 << 14;

  /* Each axis' cheapest split of a node so far: cost and position. */
  struct AxisBest {
    std::array<float, 3> cost = {std::numeric_limits<float>::infinity(),
                                 std::numeric_limits<float>::infinity(),
                                 std::numeric_limits<float>::infinity()};
    std::array<uint32_t, 3> mid = {0, 0, 0};
  };

  std::array<Buffer<PrimRef>, 3> orders;    // orders[0] is the build's order
  std::array<Buffer<float>, 3> right_cost;  // A_R n_R per axis for a split before position i
  Buffer<uint8_t> on_left;                  // by a reference's id()
  std::array<Buffer<PrimRef>, 2> scratch;   // the second only for allow_threads

  /* The buffers of n primitives but the orders and the second scratch, which the builder fills
     (the second after its own peak, on several threads). */
  explicit SweepSplitter(std::size_t n)
      : right_cost{Buffer<float>(n), Buffer<float>(n), Buffer<float>(n)},
        on_left(n),
        scratch{Buffer<PrimRef>(n), Buffer<PrimRef>()} {}
  /* The second scratch, where a node of n primitives sweeps on several threads. */
  void allow_threads(std::size_t n, int threads) {
    if (threads > 1 && n >= kParallelSweep) scratch[1] = Buffer<PrimRef>(n);
  }

  Aabb bounds(int threads) const {
    return parallel_reduce<Box4>(
               orders[0].size(), threads,
               [&](std::size_t begin, std::size_t end) {
                 Box4 box;
                 for (std::size_t i = begin; i < end; ++i) box.grow(orders[0][i]);
                 return box;
               },
               [](Box4 a, const Box4& b) {
                 a.grow(b);
                 return a;
               })
        .aabb();
  }
  uint32_t id(std::size_t i) const { return orders[0][i].id(); }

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

}  // namespace bvhlab
