#pragma once
// Building the P-k-d tree in place, top down as the homework builds its tree: the homework's
// quickselect over a subtree's own slots (subtree_slots.h) leaves the left subtree's share of
// its spheres, the smallest on the node's axis, in the left subtree; the smallest of the others
// then goes to the node and the rest stay in the right subtree. Nothing is allocated beyond the
// nodes themselves.

#include <cstddef>
#include <span>

#include "bvhlab/geom/sphere.h"
#include "bvhlab/homework/partition.h"
#include "bvhlab/pkd/pkd_tree.h"

namespace bvhlab {

struct PkdBuildConfig {
  PkdSplit split = PkdSplit::cycling;
  /* Quickselect sorts at most this many slots by insertion, as the homework's builder. */
  std::size_t cutoff = kDefaultCutoff;
  /* Threads to build with (the two subtrees of a node are built at once); the tree is the same
     for any count. */
  int threads = 1;
};

/* Rearranges `nodes`, in any order, into the P-k-d tree; a longest split writes each node's axis
   into its word. */
void build_pkd(std::span<PkdNode> nodes, const PkdBuildConfig& config);

/* The tree over `spheres`: node i starts as sphere i, then is built; the radii are kept only
   when they differ. Throws std::length_error beyond PkdNode::kMaxSpheres spheres. */
PkdTree make_pkd_tree(std::span<const Sphere> spheres, const PkdBuildConfig& config = {});

}  // namespace bvhlab
