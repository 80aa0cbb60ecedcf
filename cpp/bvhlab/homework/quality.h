#pragma once
// How good a tree is, apart from how fast it was built: the surface area heuristic (Goldsmith
// and Salmon 1987, MacDonald and Booth 1990) and how thin its boxes are.

#include <cstdint>
#include <span>

#include "bvhlab/geom/sphere.h"
#include "bvhlab/homework/node.h"

namespace bvhlab {

/* SAH constants: a node's box test costs kTraversalCost, a sphere test kIntersectionCost. */
inline constexpr double kTraversalCost = 1.0;
inline constexpr double kIntersectionCost = 1.0;

struct TreeQuality {
  /* sum over interior nodes of kTraversalCost * A(node) / A(root), plus over leaves of
     kIntersectionCost * A(leaf) / A(root): the expected tests of a random ray through the root. */
  double sah_cost = 0;
  /* Interior nodes' longest over shortest extent, weighted by surface area: 1 for cubes. */
  double area_weighted_aspect = 0;
  /* The share of interior nodes whose longest extent is over 4 times their shortest. */
  double thin_fraction = 0;
  /* The same two over the right-most spine, where the homework expected "many long, thin boxes
     on the right side of the tree" when N is far from a power of two. */
  double right_spine_aspect = 0;
  uint32_t right_spine_length = 0;
};

/* Quality of the complete tree whose leaf i holds leaf_spheres[i]. */
TreeQuality tree_quality(std::span<const Node> nodes, std::span<const Sphere> leaf_spheres);

}  // namespace bvhlab
