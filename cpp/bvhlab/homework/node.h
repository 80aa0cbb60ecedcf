#pragma once
// The homework's complete binary tree, stored implicitly in one in-order array.
//
// With one primitive a leaf and the homework's shape (a subtree of n leaves puts the first
// 2^(ceil(log2 n) - 1) on its left), the tree is fixed by n alone, so no child links are stored.
// In-order, interior nodes and leaves alternate: interior node i sits between leaves i and i+1,
// and the root of the subtree over leaves [first, first + n) is interior node first + L(n) - 1.
// Slot i holds both the box of interior node i and the primitive of leaf i: 28 bytes a sphere.

#include <bit>
#include <cstdint>
#include <span>

#include "bvhlab/geom/aabb.h"
#include "bvhlab/util/buffer.h"

namespace bvhlab {

struct Node {
  Aabb box;      /* interior node i: the bounds of its subtree */
  uint32_t leaf; /* leaf i: primitive index in the low 30 bits; interior node i: split axis above */

  static constexpr uint32_t kPrimBits = 30;
  static constexpr uint32_t kPrimMask = (1u << kPrimBits) - 1;
  static constexpr uint64_t kMaxPrims = uint64_t{1} << kPrimBits;

  uint32_t prim() const { return leaf & kPrimMask; }
  int split_axis() const { return int(leaf >> kPrimBits); }
};
static_assert(sizeof(Node) == 28);

/* The number of leaves on the left of a subtree of n >= 2 leaves: 2^(k-1), 2^k >= n minimal. */
constexpr uint32_t left_size(uint32_t n) {
  return std::bit_floor(n - 1);
}

/* The interior node at the root of the subtree over leaves [first, first + n), n >= 2. */
constexpr uint32_t root_of(uint32_t first, uint32_t n) {
  return first + left_size(n) - 1;
}

/* ceil(log2 n): the depth of the homework tree over n leaves (0 for a single leaf). */
constexpr int tree_depth(uint64_t n) {
  return n <= 1 ? 0 : int(std::bit_width(n - 1));
}

struct CompleteTree {
  Buffer<Node> nodes; /* one slot per primitive */

  uint32_t leaf_count() const { return uint32_t(nodes.size()); }
  std::size_t bytes() const { return nodes.size() * sizeof(Node); }
};

}  // namespace bvhlab
