#pragma once
// The homework's split key: "according to their smaller x coordinate", then y, then z. Ties are
// broken by primitive index, which makes the order total: every partitioning method then
// selects the same sets and builds the same tree.

#include <bit>
#include <cstdint>

#include "bvhlab/homework/node.h"

namespace bvhlab {

/* A float's bits as an unsigned integer in the float's order (negatives flipped). */
inline uint32_t ordered_bits(float f) {
  const uint32_t b = std::bit_cast<uint32_t>(f);
  return b ^ ((b >> 31) != 0 ? 0xFFFFFFFFu : 0x80000000u);
}

/* The key of a leaf slot (whose `leaf` field still holds only its primitive index). */
inline uint64_t split_key(const Node& n, int axis) {
  return uint64_t{ordered_bits(n.box.lo[axis])} << 32 | n.leaf;
}

template <int Axis>
struct ByLowerCorner {
  bool operator()(const Node& a, const Node& b) const {
    return split_key(a, Axis) < split_key(b, Axis);
  }
};

}  // namespace bvhlab
