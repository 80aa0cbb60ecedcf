#pragma once
// The homework's traversal: "simply a matter of a recursive function, which stops when a leaf is
// reached (and the sphere test is done)". A subtree is entered only if its box is hit before the
// nearest hit so far; its left side is visited first, then its right. Each box is tested just
// before the call that would enter it, so a missed box costs no call. An any-hit query returns
// from the first sphere hit, all the way up.

#include "bvhlab/geom/slab.h"
#include "bvhlab/homework/traverse.h"

namespace bvhlab {

template <class Slab, Query query, class Stats>
struct RecursiveTraversal {
  const SceneView& scene;
  const Ray& ray;
  const RayInv inv;
  Hit best;
  Stats& stats;

  /* The subtree over leaves [first, first + n), whose box the ray has hit. Both return whether
     the query is answered (only an any-hit query ever is before the end). */
  bool enter(uint32_t first, uint32_t n) {
    ++stats.nodes_visited;
    const uint32_t left = left_size(n);
    if constexpr (query == Query::any) {
      return visit(first, left) || visit(first + left, n - left);
    } else {
      visit(first, left);
      visit(first + left, n - left);
      return false;
    }
  }

  bool visit(uint32_t first, uint32_t n) {
    if (n == 1) {
      ++stats.nodes_visited;
      return test_leaf<query>(scene, first, ray, best, stats);
    }
    ++stats.box_tests;
    if (Slab::entry(scene.nodes[root_of(first, n)].box, inv, ray.tmin, best.t) != kMissed)
      return enter(first, n);
    return false;
  }
};

template <class Slab, Query query, class Stats>
Hit trace_recursive(const SceneView& scene, const Ray& ray, Stats& stats) {
  if (scene.nodes.empty()) return {};
  RecursiveTraversal<Slab, query, Stats> t{scene, ray, RayInv(ray), {ray.tmax, kNoHit}, stats};
  t.visit(0, uint32_t(scene.nodes.size()));
  return t.best;
}

}  // namespace bvhlab
