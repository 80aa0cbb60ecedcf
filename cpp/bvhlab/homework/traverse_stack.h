#pragma once
// Iterative traversals with an explicit stack of subtrees: "a non-recursive algorithm", which
// the homework suspected would be faster but "a little tricky".
//   trace_stack<Slab, false>  the recursive traversal's order (left, then right), so exactly its
//                             box tests;
//   trace_stack<Slab, true>   near child first, by the ray's sign on the node's split axis;
//   trace_nearest_entry       both children's boxes tested, the nearer entered first and the
//                             farther pushed with its entry distance, dropped if a nearer hit
//                             comes first.
// An any-hit query returns at the first sphere hit.

#include <limits>

#include "bvhlab/geom/slab.h"
#include "bvhlab/homework/traverse.h"

namespace bvhlab {

/* A subtree [first, first + n) waiting on the stack. Depth <= 30, one pending per level. */
struct PendingSubtree {
  uint32_t first, n;
};
inline constexpr int kStackSize = 32;

template <class Slab, bool by_split_sign, Query query, class Stats>
Hit trace_stack(const SceneView& scene, const Ray& ray, Stats& stats) {
  if (scene.nodes.empty()) return {};
  Hit best{ray.tmax, kNoHit};
  const RayInv inv(ray);
  PendingSubtree stack[kStackSize];
  int size = 0;
  uint32_t first = 0, n = uint32_t(scene.nodes.size());
  for (;;) {
    ++stats.nodes_visited;
    if (n == 1) {
      if (test_leaf<query>(scene, first, ray, best, stats)) return best;
    } else {
      const uint32_t left = left_size(n);
      const Node& node = scene.nodes[first + left - 1];
      ++stats.box_tests;
      if (Slab::entry(node.box, inv, ray.tmin, best.t) != kMissed) {
        if (by_split_sign && inv.sign[node.split_axis()] != 0) {
          stack[size++] = {first, left};
          first += left, n -= left;
        } else {
          stack[size++] = {first + left, n - left};
          n = left;
        }
        continue;
      }
    }
    if (size == 0) return best;
    first = stack[--size].first, n = stack[size].n;
  }
}

template <class Slab, Query query, class Stats>
Hit trace_nearest_entry(const SceneView& scene, const Ray& ray, Stats& stats) {
  if (scene.nodes.empty()) return {};
  Hit best{ray.tmax, kNoHit};
  const RayInv inv(ray);
  struct Entered {
    uint32_t first, n;
    float entry; /* where the ray enters the subtree's box; -inf for a leaf */
  };
  constexpr float kLeaf = -std::numeric_limits<float>::infinity();
  Entered stack[kStackSize];
  int size = 0;
  const auto enter = [&](uint32_t first, uint32_t n) {
    if (n == 1) return kLeaf;
    ++stats.box_tests;
    return Slab::entry(scene.nodes[root_of(first, n)].box, inv, ray.tmin, best.t);
  };
  Entered at{0, uint32_t(scene.nodes.size()), 0.0f};
  at.entry = enter(at.first, at.n);
  if (at.entry == kMissed) return best;
  for (;;) {
    ++stats.nodes_visited;
    if (at.n == 1) {
      if (test_leaf<query>(scene, at.first, ray, best, stats)) return best;
    } else {
      const uint32_t left = left_size(at.n);
      Entered l{at.first, left, 0.0f}, r{at.first + left, at.n - left, 0.0f};
      l.entry = enter(l.first, l.n);
      r.entry = enter(r.first, r.n);
      if (l.entry != kMissed && r.entry != kMissed) {
        if (r.entry < l.entry) std::swap(l, r);
        stack[size++] = r;
        at = l;
        continue;
      }
      if (l.entry != kMissed || r.entry != kMissed) {
        at = l.entry != kMissed ? l : r;
        continue;
      }
    }
    do {
      if (size == 0) return best;
      at = stack[--size];
    } while (at.entry > best.t);
  }
}

}  // namespace bvhlab
