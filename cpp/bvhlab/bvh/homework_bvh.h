#pragma once
// The homework's implicit complete tree (homework/node.h) laid out as an explicit Bvh (bvh.h), so
// that every traversal of the explicit BVHs (single rays, packets, and collapsed to 8-wide) can
// trace the homework's own tree.

#include <span>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/homework/node.h"

namespace bvhlab {

/* The tree of `nodes` (a homework builder's slots) as a Bvh of one primitive a leaf: node by
   node the same boxes, leaves in the same order (prim_ids[i] is leaf i's primitive, so a hit's
   leaf is the same number in both), children side by side in depth-first order, left first.
   `boxes` are the builder's input, in scene order: a leaf's box is its primitive's, which the
   implicit tree does not keep (slot i's box is interior node i's). */
Bvh bvh_of_complete_tree(std::span<const Node> nodes, std::span<const Aabb> boxes);

}  // namespace bvhlab
