#pragma once
// The SAH cost of an 8-wide BVH in Embree 3's cost model (embree_stats.h), so that bvhlab's trees
// and Embree's are compared on one scale: (sum over nodes of A(node) + sum over leaves of
// blocks(leaf) * A(leaf)) / A(root), A the surface area of the box the parent holds for the
// child (the root's: the union of its children), a block up to kEmbreeBlock primitives.

#include "bvhlab/bvh/wide/wide_bvh.h"

namespace bvhlab {

/* Embree 3.13 stores spheres in blocks of eight ("curve8v" leaves of its BVH8). */
inline constexpr uint32_t kEmbreeBlock = 8;

double embree_scale_sah(const WideBvh& wide);

}  // namespace bvhlab
