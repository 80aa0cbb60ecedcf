#include "bvhlab/pkd/packet_traverse.h"

#include <limits>
#include <type_traits>

#include "bvhlab/bvh/packet/kernels.h"
#include "bvhlab/pkd/traverse.h"
#include "bvhlab/trace/batch.h"

namespace bvhlab {

namespace {

template <class Stats>
inline void count(Stats& stats, LaneMask mask, uint64_t TraversalStats::*field) {
  if constexpr (!std::is_same_v<Stats, NoStats>) stats.add(mask, field);
}

/* Each lane's interval in one node's subtree. */
struct Spans {
  alignas(64) float t0[kPacketSize];
  alignas(64) float t1[kPacketSize];
};

constexpr LaneMask bit(int lane) {
  return LaneMask{1} << lane;
}

/* The lanes of `mask` that visit the node: an open interval that starts before the nearest hit
   so far, the single-ray traversal's condition. */
inline LaneMask visiting(const Spans& s, const PacketHits& best, LaneMask mask) {
  LaneMask open = 0;
  for (LaneMask m = mask; m != 0; m &= m - 1) {
    const int l = __builtin_ctz(m);
    open |= s.t0[l] <= s.t1[l] && s.t0[l] <= best.t[l] ? bit(l) : 0;
  }
  return open;
}

/* A node's sphere against the lanes of `mask`, hit.h's rule per lane: one lane at a time
   through sphere.h's intersect, or all at once through the BVH packet's AVX-512 sphere test,
   the same arithmetic. */
struct SphereScalar {
  static void test(const Sphere& sphere, uint32_t prim, uint32_t node, const RayPacket& p,
                   LaneMask mask, PacketHits& best) {
    for (LaneMask m = mask; m != 0; m &= m - 1) {
      const int l = __builtin_ctz(m);
      const Hit hit{intersect(sphere, p.rays[l], best.t[l]), prim, node};
      if (hit.t != std::numeric_limits<float>::infinity() && hit.improves_on(best[l]))
        best.t[l] = hit.t, best.prim[l] = prim, best.leaf[l] = node;
    }
  }
};
struct SphereAvx512 {
  BVHLAB_AVX512 static void test(const Sphere& sphere, uint32_t prim, uint32_t node,
                                 const RayPacket& p, LaneMask mask, PacketHits& best) {
    PacketAvx512::Lanes lanes = PacketAvx512::load(p, best);
    PacketAvx512::sphere(sphere, prim, node, mask, lanes);
    PacketAvx512::store(lanes, best);
  }
};

/* A child with the lanes that go on into it and their intervals there. */
struct Child {
  LaneMask lanes = 0;
  Spans spans;  // set for the lanes of `lanes` only
};

template <Query query, class Kernel, class Stats>
void trace_packet(const PkdView& tree, const RayPacket& p, PacketHits& best, Stats& stats) {
  const uint64_t n = tree.nodes.size();
  if (n == 0) return;
  struct Pending {
    uint64_t node;
    float reach;
    Child child;
  };
  Pending stack[64];  // one entry a level at most: the tree is at most 31 levels deep
  int top = 0;
  Spans spans;
  for (int l = 0; l < kPacketSize; ++l) {
    spans.t0[l] = p.tmin[l], spans.t1[l] = p.tmax[l];
    clip_to_bounds(tree.bounds, p.inv[l], spans.t0[l], spans.t1[l]);
  }
  LaneMask done = 0;  // any-hit: lanes that have a hit, which go no further
  LaneMask lanes = p.valid;
  uint64_t node = 0;
  float reach = tree.reach_of(0, tree.radius);
  for (;;) {
    for (LaneMask active; node < n && (active = visiting(spans, best, lanes)) != 0;) {
      count(stats, active, &TraversalStats::nodes_visited);
      count(stats, active, &TraversalStats::sphere_tests);
      const PkdNode& nd = tree.nodes[node];
      Kernel::test({nd.center, tree.radius_of(node)}, nd.id(), uint32_t(node), p, active, best);
      if constexpr (query == Query::any) {
        for (LaneMask m = active; m != 0; m &= m - 1)
          done |= best.prim[__builtin_ctz(m)] != kNoHit ? bit(__builtin_ctz(m)) : 0;
        if ((p.valid & ~done) == 0) return;
        active &= ~done;
        if (active == 0) break;  // every lane here has its hit; others wait on the stack
      }
      const uint64_t left = 2 * node + 1, right = left + 1;
      if (left >= n) break;  // a leaf: no plane to clip at
      const int axis = tree.axis(node);
      const float left_reach = tree.reach_of(left, reach),
                  right_reach = tree.reach_of(right, reach);
      const PkdPlanes planes = widened_planes(nd.center[axis], left_reach, right_reach);
      Child to_left, to_right;  // a lane's span is read only where its bit is set
      for (LaneMask m = active; m != 0; m &= m - 1) {
        const int l = __builtin_ctz(m);
        const float o = p.origin[axis][l], t0 = spans.t0[l], t1 = spans.t1[l];
        if (p.dir[axis][l] == 0.0f) {  // parallel to the plane: a side holds the ray or not
          if (o <= planes.upper)
            to_left.spans.t0[l] = t0, to_left.spans.t1[l] = t1, to_left.lanes |= bit(l);
          if (o >= planes.lower)
            to_right.spans.t0[l] = t0, to_right.spans.t1[l] = t1, to_right.lanes |= bit(l);
          continue;
        }
        const bool rising = (p.negative[axis] >> l & 1) == 0;
        const PkdCrossing c = cross_planes(planes, o, p.inv_dir[axis][l], rising, reach);
        Child& near = rising ? to_left : to_right;
        Child& far = rising ? to_right : to_left;
        near.spans.t0[l] = t0, near.spans.t1[l] = std::min(t1, c.near_end), near.lanes |= bit(l);
        if (!(c.far_start > t1))  // NaN, 0 * inf on a plane, keeps the far child
          far.spans.t0[l] = std::max(t0, c.far_start), far.spans.t1[l] = t1, far.lanes |= bit(l);
      }
      if (right >= n) to_right.lanes = 0;
      // The first active lane's near child first; a lane parallel to the plane goes left first.
      const int first = __builtin_ctz(active);
      const bool left_first = p.dir[axis][first] == 0.0f || (p.negative[axis] >> first & 1) == 0;
      Child& next = left_first ? to_left : to_right;
      const Child& later = left_first ? to_right : to_left;
      if (later.lanes != 0)
        stack[top++] = {left_first ? right : left, left_first ? right_reach : left_reach, later};
      node = left_first ? left : right;
      reach = left_first ? left_reach : right_reach;
      lanes = next.lanes;
      spans = next.spans;
    }
    if (top == 0) return;
    const Pending& pending = stack[--top];
    node = pending.node, reach = pending.reach;
    lanes = pending.child.lanes & ~done, spans = pending.child.spans;
  }
}

struct Scalar {
  template <Query q, class Stats>
  static void trace(const PkdView& tree, const RayPacket& p, PacketHits& h, Stats& s) {
    trace_packet<q, SphereScalar>(tree, p, h, s);
  }
};
struct Avx512 {
  template <Query q, class Stats>
  BVHLAB_AVX512 __attribute__((flatten)) static void trace(const PkdView& tree, const RayPacket& p,
                                                           PacketHits& h, Stats& s) {
    trace_packet<q, SphereAvx512>(tree, p, h, s);
  }
};

}  // namespace

void trace_pkd_packet16_avx512(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                               int threads) {
  EachPacket<PkdView, Avx512>::trace(t, r, q, h, threads);
}
void count_pkd_packet16_avx512(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                               std::span<TraversalStats> s, int threads) {
  EachPacket<PkdView, Avx512>::counted(t, r, q, h, s, threads);
}
void trace_pkd_packet16_scalar(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                               int threads) {
  EachPacket<PkdView, Scalar>::trace(t, r, q, h, threads);
}
void count_pkd_packet16_scalar(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                               std::span<TraversalStats> s, int threads) {
  EachPacket<PkdView, Scalar>::counted(t, r, q, h, s, threads);
}

}  // namespace bvhlab
