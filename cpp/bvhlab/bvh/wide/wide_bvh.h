#pragma once
// An 8-wide BVH: a binary Bvh collapsed so that each node holds up to eight children's boxes in
// structure-of-arrays form, one SIMD lane a child (Wald et al. 2008, "Getting Rid of Packets";
// Dammertz et al. 2008, "Shallow Bounding Volume Hierarchies for Fast SIMD Ray Tracing").

#include <cstdint>
#include <vector>

#include "bvhlab/bvh/bvh.h"

namespace bvhlab {

inline constexpr int kWidth = 8;

/* 256 bytes, four cache lines. bounds rows: lo_x lo_y lo_z hi_x hi_y hi_z, lane i is child i.
   A child is a leaf of prim_ids[ref, ref + count) if count > 0, else the node nodes[ref]; an
   unused lane has count 0, ref kEmptyLane and an inverted infinite box (lo +inf, hi -inf), which
   every ray misses: whichever plane a ray's sign picks, its near t is +inf or its far t -inf. */
struct alignas(64) WideNode {
  float bounds[6][kWidth];
  uint32_t ref[kWidth];
  uint32_t count[kWidth];

  static constexpr uint32_t kEmptyLane = 0xFFFFFFFFu;
  bool used(int lane) const { return ref[lane] != kEmptyLane; }
  Aabb box(int lane) const {
    return {{bounds[0][lane], bounds[1][lane], bounds[2][lane]},
            {bounds[3][lane], bounds[4][lane], bounds[5][lane]}};
  }
};
static_assert(sizeof(WideNode) == 256);

/* nodes[0] is the root; prim_ids are the binary tree's, so leaf-ordered spheres are shared. */
struct WideBvh {
  std::vector<WideNode> nodes;
  std::vector<uint32_t> prim_ids;

  std::size_t bytes() const {
    return nodes.size() * sizeof(WideNode) + prim_ids.size() * sizeof(uint32_t);
  }
};

/* Each wide node takes a binary node's two children, then repeatedly replaces its interior child
   of largest surface area by that child's two children, until it has eight or only leaves (the
   greedy collapse of Wald et al. 2008). A binary tree that is a single leaf becomes a root with
   one leaf child. */
WideBvh collapse_to_wide(const Bvh& bvh);

}  // namespace bvhlab
