// Full sweep SAH (sweep_splitter.h): the primitives are sorted by centroid on each axis once, up
// front, then every node's split is the cheapest of all, O(N log N) over a balanced tree. Below
// kMedianDepth a node is split at the object median of its longest centroid axis. On several
// threads the sorts are cut between them too.

#include "bvhlab/bvh/bvh_top_down.h"
#include "bvhlab/bvh/sorted_refs.h"
#include "bvhlab/bvh/sweep_splitter.h"

namespace bvhlab {

Bvh build_sah_sweep(std::span<const Aabb> boxes, const BvhConfig& config) {
  const std::size_t n = boxes.size();
  SweepSplitter splitter(n);
  {
    Buffer<uint64_t> a(n), b(n);
    for (int axis = 0; axis < 3; ++axis)
      splitter.orders[axis] = sorted_by(boxes, axis, a, b, config.threads);
  }
  // After the sort's buffers are gone, so that it adds to the peak only what it must.
  splitter.allow_threads(n, config.threads);
  return build_top_down(uint32_t(n), config, splitter);
}

}  // namespace bvhlab
