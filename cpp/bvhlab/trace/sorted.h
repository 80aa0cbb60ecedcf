#pragma once
// A stream method for incoherent rays: the batch is put in an order that makes neighbours alike
// before a packet traversal takes it 16 consecutive rays at a time, and the hits are put back.
// The order is that of a key, the direction's octant (its three signs) above the Morton code of
// the origin quantised to 2^10 cells an axis of the origin bounds (of a fixed-size piece): rays
// that leave one region of the scene into one octant then share a packet, as in the ray sorting of
// Aila & Karras
// ("Architecture Considerations for Tracing Incoherent Rays", HPG 2010) and Garanzha & Loop
// ("Fast Ray Sorting and Breadth-First Packet Traversal for GPU Ray Tracing", EG 2010), here on
// a CPU's 16-ray packets. The sort is an LSD radix sort, and it is part of the timed trace.
// No nearest hit changes, nor any occlusion flag: a packet traversal answers each lane's nearest
// hit as the single-ray traversal does. Which sphere an any-hit answer names may change, as it
// depends on the packet's other lanes.

#include <cstddef>
#include <cstdint>
#include <span>

#include "bvhlab/geom/ray.h"
#include "bvhlab/trace/batch_fn.h"
#include "bvhlab/util/buffer.h"

namespace bvhlab {

/* The sort key of one ray within origin bounds [lo, lo + 1024 / scale): octant (bit a set where
   dir[a] is negative, with -0 as +0) in bits 30-32, the origin's Morton code below (x lowest). An
   origin outside the bounds, or NaN, is clamped to them. */
uint64_t coherence_key(const Ray& ray, Vec3 lo, Vec3 scale);

/* A permutation of [0, rays.size()): the batch cut in contiguous pieces of a fixed size, each in
   ascending coherence_key order over its own origin bounds, ties in index order; the pieces are
   shared among `threads` threads, and the order does not depend on their count. */
Buffer<std::size_t> coherent_order(std::span<const Ray> rays, int threads = 1);

/* A packet traversal's batch functions (batch_fn.h) run on the batch reordered by
   coherent_order, with each answer put back at its ray; sorted_trace and sorted_count are them as
   registry lines. */
void trace_sorted(TraceBatchFn trace, const TreeView& tree, std::span<const Ray> rays, Query query,
                  std::span<Hit> hits, int threads);
void count_sorted(CountBatchFn count, const TreeView& tree, std::span<const Ray> rays, Query query,
                  std::span<Hit> hits, std::span<TraversalStats> stats, int threads);

template <TraceBatchFn Trace>
void sorted_trace(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h, int n) {
  trace_sorted(Trace, t, r, q, h, n);
}
template <CountBatchFn Count>
void sorted_count(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                  std::span<TraversalStats> s, int n) {
  count_sorted(Count, t, r, q, h, s, n);
}

}  // namespace bvhlab
