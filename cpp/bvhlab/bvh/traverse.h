#pragma once
// Traversal of the explicit BVH (bvh.h): iterative, with a stack; at an interior node both
// children's boxes are tested, the nearer by entry distance is entered and the farther pushed
// with its entry, and dropped when popped if a nearer hit has been found meanwhile. Leaves test
// their spheres with intersect() and keep hit.h's rule: an exact tie in t goes to the lower index.
// An any-hit query returns at the first sphere hit. trace/traversals.cpp registers it ("binary").

#include <limits>
#include <span>
#include <vector>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/slab.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/homework/traverse.h"
#include "bvhlab/trace/batch_fn.h"
#include "bvhlab/util/parallel.h"

namespace bvhlab {

/* What a traversal reads: the tree, and the sphere of prim_ids[i] at leaf_spheres[i], so that a
   leaf's spheres are contiguous (as spheres_in_leaf_order does for the homework tree). */
struct BvhView {
  std::span<const BvhNode> nodes;
  std::span<const uint32_t> prim_ids;
  std::span<const Sphere> leaf_spheres;
};

/* The spheres in prim_ids order, into `out` (one per primitive), on `threads` threads. */
inline void gather_bvh_spheres(std::span<const uint32_t> prim_ids, std::span<const Sphere> spheres,
                               std::span<Sphere> out, int threads = 1) {
  parallel_for(prim_ids.size(), threads, [&](std::size_t i) { out[i] = spheres[prim_ids[i]]; });
}
inline std::vector<Sphere> bvh_leaf_spheres(std::span<const uint32_t> prim_ids,
                                            std::span<const Sphere> spheres) {
  std::vector<Sphere> out(prim_ids.size());
  gather_bvh_spheres(prim_ids, spheres, out);
  return out;
}

/* The nearest of leaf_spheres[first, first + count); Hit::leaf is the position in prim_ids.
   Returns whether the query is answered: an any-hit query is at its first hit. */
template <Query query, class Stats>
inline bool test_bvh_leaf(std::span<const uint32_t> prim_ids, std::span<const Sphere> spheres,
                          uint32_t first, uint32_t count, const Ray& ray, Hit& best, Stats& stats) {
  for (uint32_t i = first; i < first + count; ++i) {
    ++stats.sphere_tests;
    const float t = intersect(spheres[i], ray, best.t);
    if (t == std::numeric_limits<float>::infinity()) continue;
    const Hit hit{t, prim_ids[i], i};  // prim_ids read only on a hit: it is another array
    if (hit.improves_on(best)) best = hit;
    if constexpr (query == Query::any) return true;
  }
  return false;
}

template <class Slab, Query query, class Stats>
Hit trace_bvh(const BvhView& bvh, const Ray& ray, Stats& stats) {
  if (bvh.nodes.empty()) return {};
  Hit best{ray.tmax, kNoHit};
  const RayInv inv(ray);
  ++stats.box_tests;
  if (Slab::entry(bvh.nodes[0].box, inv, ray.tmin, best.t) == kMissed) return best;
  struct Pending {
    uint32_t node;
    float entry;
  };
  Pending stack[kBvhMaxDepth];  // one pending sibling per level at most
  int size = 0;
  uint32_t at = 0;
  for (;;) {
    ++stats.nodes_visited;
    const BvhNode& node = bvh.nodes[at];
    if (node.is_leaf()) {
      if (test_bvh_leaf<query>(bvh.prim_ids, bvh.leaf_spheres, node.first, node.count, ray, best,
                               stats))
        return best;
    } else {
      ++stats.box_tests;
      ++stats.box_tests;
      const float left = Slab::entry(bvh.nodes[node.first].box, inv, ray.tmin, best.t);
      const float right = Slab::entry(bvh.nodes[node.first + 1].box, inv, ray.tmin, best.t);
      if (left != kMissed || right != kMissed) {
        const bool right_first = right < left;
        at = node.first + (right_first ? 1 : 0);
        const float other = right_first ? left : right;
        if (other != kMissed) stack[size++] = {node.first + (right_first ? 0 : 1), other};
        continue;
      }
    }
    do {
      if (size == 0) return best;
      --size;
    } while (stack[size].entry > best.t);
    at = stack[size].node;
  }
}

}  // namespace bvhlab
