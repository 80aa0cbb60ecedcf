#include "bvhlab/bvh/packet/traverse.h"

#include <type_traits>

#include "bvhlab/bvh/packet/kernels.h"
#include "bvhlab/trace/batch.h"

namespace bvhlab {

namespace {

/* Per lane, PacketStats gathers what the single-ray traversal's counters do; NoStats nothing. */
template <class Stats>
inline void count(Stats& stats, LaneMask mask, uint64_t TraversalStats::*field, int times = 1) {
  if constexpr (!std::is_same_v<Stats, NoStats>)
    for (int i = 0; i < times; ++i) stats.add(mask, field);
}

/* The lanes of `mask` that have a hit. */
inline LaneMask hit_lanes(const PacketHits& best, LaneMask mask) {
  LaneMask hit = 0;
  for (LaneMask m = mask; m != 0; m &= m - 1) {
    const int l = __builtin_ctz(m);
    hit |= best.prim[l] != kNoHit ? LaneMask{1} << l : 0;
  }
  return hit;
}

template <Query query, class Kernel, class Stats>
inline void trace_packet(const BvhView& bvh, const RayPacket& p, PacketHits& best, Stats& stats) {
  if (bvh.nodes.empty()) return;
  LaneMask done = 0;  // any-hit: lanes that have found a sphere, which go no further
  alignas(64) float entry[2][kPacketSize];
  count(stats, p.valid, &TraversalStats::box_tests);
  LaneMask active = Kernel::box(bvh.nodes[0].box, p, best, p.valid, entry[0]);
  struct Pending {
    uint32_t node;
    LaneMask lanes;
  };
  Pending stack[kBvhMaxDepth];  // one pending sibling per level at most
  int size = 0;
  uint32_t at = 0;
  while (active != 0) {
    const BvhNode& node = bvh.nodes[at];
    count(stats, active, &TraversalStats::nodes_visited);
    if (node.is_leaf()) {
      count(stats, active, &TraversalStats::sphere_tests, int(node.count));
      Kernel::leaf(bvh.prim_ids, bvh.leaf_spheres, node.first, node.count, p, active, best);
      if constexpr (query == Query::any) {
        done |= hit_lanes(best, active);
        if ((p.valid & ~done) == 0) return;
      }
    } else {
      count(stats, active, &TraversalStats::box_tests, 2);
      const LaneMask left = Kernel::box(bvh.nodes[node.first].box, p, best, active, entry[0]);
      const LaneMask right = Kernel::box(bvh.nodes[node.first + 1].box, p, best, active, entry[1]);
      if (left != 0 && right != 0) {
        const LaneMask both = left & right;
        const int l = __builtin_ctz(both != 0 ? both : left);
        const bool right_first = both != 0 && entry[1][l] < entry[0][l];
        stack[size++] = {node.first + (right_first ? 0 : 1), right_first ? left : right};
        at = node.first + (right_first ? 1 : 0);
        active = right_first ? right : left;
        continue;
      }
      if ((left | right) != 0) {
        at = node.first + (left != 0 ? 0 : 1);
        active = left | right;
        continue;
      }
    }
    active = 0;
    while (active == 0 && size > 0) {  // lanes that have found nearer hits since drop out
      const Pending pending = stack[--size];
      LaneMask lanes = pending.lanes;
      if constexpr (query == Query::any) {  // the closest-hit path stays as it was timed
        lanes &= ~done;
        if (lanes == 0) continue;
      }
      count(stats, lanes, &TraversalStats::box_tests);
      at = pending.node;
      active = Kernel::box(bvh.nodes[at].box, p, best, lanes, entry[0]);
    }
  }
}

/* The two kernels' traversals, for EachPacket; AVX-512's compiled for it, its kernel inlined. */
struct Scalar {
  template <Query q, class Stats>
  static void trace(const BvhView& b, const RayPacket& p, PacketHits& h, Stats& s) {
    trace_packet<q, PacketScalar>(b, p, h, s);
  }
};
struct Avx512 {
  template <Query q, class Stats>
  BVHLAB_AVX512 __attribute__((flatten)) static void trace(const BvhView& b, const RayPacket& p,
                                                           PacketHits& h, Stats& s) {
    trace_packet<q, PacketAvx512>(b, p, h, s);
  }
};

}  // namespace

void trace_packet16_avx512(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                           int threads) {
  EachPacket<BvhView, Avx512>::trace(t, r, q, h, threads);
}
void count_packet16_avx512(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                           std::span<TraversalStats> s, int threads) {
  EachPacket<BvhView, Avx512>::counted(t, r, q, h, s, threads);
}
void trace_packet16_scalar(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                           int threads) {
  EachPacket<BvhView, Scalar>::trace(t, r, q, h, threads);
}
void count_packet16_scalar(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                           std::span<TraversalStats> s, int threads) {
  EachPacket<BvhView, Scalar>::counted(t, r, q, h, s, threads);
}

}  // namespace bvhlab
