#pragma once
// The balanced P-k-d tree (Wald et al., "CPU Ray Tracing Large Particle Data with Balanced P-k-d
// Trees", IEEE Vis 2015): the homework's complete tree of median splits with cycling axes, but
// with every node a sphere and no boxes at all. The N spheres are the N nodes of a left-balanced
// complete binary tree in heap order (node i's children are 2i + 1 and 2i + 2; every level full
// but the last, which fills from the left), and each node splits its subtree at its own centre:
// its left subtree's centres lie at or below it on the node's split axis, its right's at or
// above. The tree is the sphere array itself, 16 bytes a sphere, plus one radius bound.

#include <bit>
#include <cstdint>
#include <span>

#include "bvhlab/geom/aabb.h"
#include "bvhlab/geom/vec3.h"
#include "bvhlab/util/buffer.h"

namespace bvhlab {

/* How a node's split axis is chosen: cycling x, y, z with depth, as the homework tree's, or
   along its subtree's longest extent (the homework's other builder), kept in the node. */
enum class PkdSplit : uint8_t { cycling, longest };

struct PkdNode {
  Vec3 center;
  uint32_t word; /* the sphere's index in the low 30 bits; the longest split's axis above */

  static constexpr uint32_t kIdBits = 30;
  static constexpr uint32_t kIdMask = (1u << kIdBits) - 1;
  static constexpr uint64_t kMaxSpheres = uint64_t{1} << kIdBits;

  uint32_t id() const { return word & kIdMask; }
  int stored_axis() const { return int(word >> kIdBits); }
};
static_assert(sizeof(PkdNode) == 16);

/* The depth of heap node i (the root's is 0). */
constexpr int pkd_depth(uint64_t i) {
  return int(std::bit_width(i + 1)) - 1;
}

/* The number of nodes in the subtree of heap node i, in a tree of n nodes: level j below i holds
   the run [(i + 1) 2^j - 1, (i + 2) 2^j - 1), cut at n. */
constexpr uint64_t pkd_subtree_size(uint64_t i, uint64_t n) {
  uint64_t size = 0;
  for (uint64_t first = i, width = 1; first < n; first = 2 * first + 1, width *= 2)
    size += (n - first < width) ? n - first : width;
  return size;
}

/* Heap nodes that keep the largest radius in their subtree when the radii differ: the top 16
   levels, 256 KiB; deeper subtrees take their deepest such ancestor's. */
inline constexpr uint64_t kPkdBoundNodes = (uint64_t{1} << 16) - 1;

/* What a traversal reads: the nodes, how to find each one's axis, and how far a subtree's
   spheres reach across a split plane. Every sphere has the radius `radius` unless `radii` is
   given, one a node, with `subtree_radius` the largest in each of the first kPkdBoundNodes
   subtrees. */
struct PkdView {
  std::span<const PkdNode> nodes;
  PkdSplit split = PkdSplit::cycling;
  float radius = 0.0f; /* the largest radius */
  std::span<const float> radii;
  std::span<const float> subtree_radius;
  Aabb bounds{}; /* every sphere, whole: the root's cell, which no plane bounds */

  int axis(uint64_t i) const {
    return split == PkdSplit::cycling ? pkd_depth(i) % 3 : nodes[i].stored_axis();
  }
  float radius_of(uint64_t i) const { return radii.empty() ? radius : radii[i]; }
  /* The largest radius in node i's subtree, or at most `above`, its parent's. */
  float reach_of(uint64_t i, float above) const {
    return i < subtree_radius.size() ? subtree_radius[i] : above;
  }
};

struct PkdTree {
  Buffer<PkdNode> nodes;
  PkdSplit split = PkdSplit::cycling;
  float radius = 0.0f;
  Buffer<float> radii;          /* empty when every sphere has the same radius */
  Buffer<float> subtree_radius; /* empty then too */
  Aabb bounds{};

  PkdView view() const { return {nodes, split, radius, radii, subtree_radius, bounds}; }
  std::size_t bytes() const {
    return nodes.size() * sizeof(PkdNode) + (radii.size() + subtree_radius.size()) * sizeof(float);
  }
};

}  // namespace bvhlab
