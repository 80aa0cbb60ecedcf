#pragma once
// The homework's traversal: "simply a matter of a recursive function, which stops when a leaf is
// reached (and the sphere test is done)". Each interior node's box is tested against the nearest
// hit so far, then its left and then its right subtree are visited.

#include "slab.h"
#include "traverse.h"

namespace bvhlab {

template <class Slab, class Stats>
void visit_recursive(const SceneView& scene, const Ray& ray, const RayInv& inv, uint32_t first,
                     uint32_t n, Hit& best, Stats& stats) {
  ++stats.nodes_visited;
  if (n == 1) return test_leaf(scene, scene.nodes[first], ray, best, stats);
  const uint32_t left = left_size(n);
  ++stats.box_tests;
  if (Slab::entry(scene.nodes[first + left - 1].box, inv, ray.tmin, best.t) == kMissed) return;
  visit_recursive<Slab>(scene, ray, inv, first, left, best, stats);
  visit_recursive<Slab>(scene, ray, inv, first + left, n - left, best, stats);
}

template <class Slab, class Stats>
Hit trace_recursive(const SceneView& scene, const Ray& ray, Stats& stats) {
  Hit best;
  if (scene.nodes.empty()) return best;
  best.t = ray.tmax;
  visit_recursive<Slab>(scene, ray, RayInv(ray), 0, uint32_t(scene.nodes.size()), best, stats);
  return best;
}

}  // namespace bvhlab
