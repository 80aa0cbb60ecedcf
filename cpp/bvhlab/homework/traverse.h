#pragma once
// What the traversals of the complete tree share: the view they read, the leaf test, and the
// counters of the timed path. Each traversal is one function template over (box test, query,
// counting) in traverse_recursive.h or traverse_stack.h; trace/traversals.cpp registers them.

#include <limits>
#include <span>
#include <string_view>

#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/homework/node.h"
#include "bvhlab/trace/batch_fn.h"

namespace bvhlab {

/* What a traversal reads: the tree, and leaf i's sphere at leaf_spheres[i], so that neighbouring
   leaves share cache lines (see spheres_in_leaf_order). Hits name the sphere's index in the
   scene. */
struct SceneView {
  std::span<const Node> nodes;
  std::span<const Sphere> leaf_spheres;
};

/* The spheres gathered so that leaf i's is at i. (Permuting in place would save the copy, but
   following the permutation's cycles is a chain of dependent cache misses: 8 times slower at
   10^7 spheres.) */
Buffer<Sphere> spheres_in_leaf_order(std::span<const Node> nodes, std::span<const Sphere> spheres);
/* The same into `out` (one per node). */
void gather_leaf_spheres(std::span<const Node> nodes, std::span<const Sphere> spheres,
                         std::span<Sphere> out);

/* A stand-in for TraversalStats on the timed path: its counters count nothing. */
struct NoStats {
  struct Nothing {
    constexpr Nothing& operator++() { return *this; }
  };
  Nothing nodes_visited, box_tests, sphere_tests;
};

inline constexpr std::string_view kDefaultTraversal = "recursive";
inline constexpr std::string_view kDefaultSlab = "williams";

/* The nearest sphere a leaf holds, tested as the homework does: once a leaf is reached. Returns
   whether the query is answered: an any-hit query is once a sphere is hit. */
template <Query query, class Stats>
inline bool test_leaf(const SceneView& scene, uint32_t leaf, const Ray& ray, Hit& best,
                      Stats& stats) {
  ++stats.sphere_tests;
  const Hit hit{intersect(scene.leaf_spheres[leaf], ray, best.t), scene.nodes[leaf].prim(), leaf};
  if (hit.t != std::numeric_limits<float>::infinity() && hit.improves_on(best)) {
    best = hit;
    return query == Query::any;
  }
  return false;
}

}  // namespace bvhlab
