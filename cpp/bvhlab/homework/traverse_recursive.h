#pragma once
// The homework's traversal: "simply a matter of a recursive function, which stops when a leaf is
// reached (and the sphere test is done)". A subtree is entered only if its box is hit before the
// nearest hit so far; its left side is visited first, then its right. Each box is tested just
// before the call that would enter it, so a missed box costs no call.

#include "bvhlab/geom/slab.h"
#include "bvhlab/homework/traverse.h"

namespace bvhlab {

template <class Slab, class Stats>
struct RecursiveTraversal {
  const SceneView& scene;
  const Ray& ray;
  const RayInv inv;
  Hit best;
  Stats& stats;

  /* The subtree over leaves [first, first + n), whose box the ray has hit. */
  void enter(uint32_t first, uint32_t n) {
    ++stats.nodes_visited;
    const uint32_t left = left_size(n);
    visit(first, left);
    visit(first + left, n - left);
  }

  void visit(uint32_t first, uint32_t n) {
    if (n == 1) {
      ++stats.nodes_visited;
      return test_leaf(scene, first, ray, best, stats);
    }
    ++stats.box_tests;
    if (Slab::entry(scene.nodes[root_of(first, n)].box, inv, ray.tmin, best.t) != kMissed)
      enter(first, n);
  }
};

template <class Slab, class Stats>
Hit trace_recursive(const SceneView& scene, const Ray& ray, Stats& stats) {
  if (scene.nodes.empty()) return {};
  RecursiveTraversal<Slab, Stats> t{scene, ray, RayInv(ray), {ray.tmax, kNoHit}, stats};
  t.visit(0, uint32_t(scene.nodes.size()));
  return t.best;
}

}  // namespace bvhlab
