#pragma once
// How good an explicit BVH (bvh.h) is, apart from how fast it was built: its SAH cost in
// quality.h's convention, its EPO, and its shape.

#include <cstdint>
#include <span>
#include <vector>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/homework/node.h"

namespace bvhlab {

struct BvhQuality {
  /* sum over interior nodes of kTraversalCost * A(node) / A(root), plus over leaves of
     kIntersectionCost * count * A(leaf) / A(root) (quality.h's constants, both 1). */
  double sah_cost = 0;
  /* Effective primitive overlap (Aila, Karras and Laine 2013, "On Quantifying the Relationship
     between SAH and Performance"): sum over nodes n of c(n) * A(Q(n)) / A(S), where S is all the
     spheres' surface, Q(n) the part of it inside n's box that belongs to spheres outside n's
     subtree, and c(n) the SAH's cost of n (kTraversalCost, or kIntersectionCost * count for a
     leaf). Estimated by Monte Carlo: points uniform on the spheres' surface, each adding c(n)
     for every node whose box holds it but not its sphere; epo_stderr is the estimate's standard
     error. */
  double epo = 0;
  double epo_stderr = 0;
  uint32_t epo_samples = 0;
  uint64_t nodes = 0;
  uint64_t leaves = 0;
  int depth = 0;                    /* of the deepest leaf; the root is at 0 */
  std::vector<uint64_t> leaf_sizes; /* leaf_sizes[k]: leaves of k primitives */
  double bytes_per_sphere = 0;      /* nodes and prim_ids, as Bvh::bytes() */
};

/* `spheres` in scene order (prim_ids index them). Deterministic for a given seed. */
BvhQuality bvh_quality(const Bvh& bvh, std::span<const Sphere> spheres,
                       uint32_t epo_samples = 1u << 16, uint64_t seed = 1);

/* The homework's complete tree (node.h) as a Bvh of one sphere a leaf, so that it is measured the
   same way (homework_bvh.h's, each leaf's box its sphere's); leaf_spheres as
   spheres_in_leaf_order gives them. */
Bvh bvh_of_complete_tree(std::span<const Node> nodes, std::span<const Sphere> leaf_spheres);

}  // namespace bvhlab
