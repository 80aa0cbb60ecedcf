#pragma once
// Traversals of the complete tree, chosen by name with the box test they use. Each is one
// function template over (box test, counting); traverse.cpp instantiates the grid.

#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/homework/node.h"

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

using TraverseFn = Hit (*)(const SceneView&, const Ray&);
using CountedTraverseFn = Hit (*)(const SceneView&, const Ray&, TraversalStats&);

struct Traversal {
  std::string name; /* "<traversal>" */
  std::string slab; /* the box test's name */
  TraverseFn trace;
  CountedTraverseFn trace_counted;
};

inline constexpr std::string_view kDefaultTraversal = "recursive";
inline constexpr std::string_view kDefaultSlab = "williams";

std::vector<std::string_view> traversal_names();
std::vector<std::string_view> slab_names();
/* The traversal with this name and box test, or nullptr if either name is unknown. */
const Traversal* find_traversal(std::string_view name, std::string_view slab = kDefaultSlab);

/* The nearest sphere a leaf holds, tested as the homework does: once a leaf is reached. */
template <class Stats>
inline void test_leaf(const SceneView& scene, uint32_t leaf, const Ray& ray, Hit& best,
                      Stats& stats) {
  ++stats.sphere_tests;
  const Hit hit{intersect(scene.leaf_spheres[leaf], ray, best.t), scene.nodes[leaf].prim(), leaf};
  if (hit.t != std::numeric_limits<float>::infinity() && hit.improves_on(best)) best = hit;
}

}  // namespace bvhlab
