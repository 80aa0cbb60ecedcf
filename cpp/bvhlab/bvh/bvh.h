#pragma once
// An explicit binary BVH as plain data (after madmann91/bvh v2): nodes in one array, children
// side by side, leaves holding runs of a primitive index array. Unlike the homework's implicit
// tree (node.h) a leaf may hold several primitives and the shape follows the geometry. Builders
// take only boxes, know nothing of spheres, and are chosen by name like build.h's.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "bvhlab/geom/aabb.h"
#include "bvhlab/util/buffer.h"

namespace bvhlab {

/* count == 0: an interior node whose children are nodes[first] and nodes[first + 1];
   count > 0: a leaf of the primitives prim_ids[first, first + count). */
struct BvhNode {
  Aabb box;
  uint32_t first;
  uint32_t count;

  bool is_leaf() const { return count != 0; }
};
static_assert(sizeof(BvhNode) == 32);

/* nodes[0] is the root; every child has a higher index than its parent. */
struct Bvh {
  Buffer<BvhNode> nodes;  // huge pages: faulted in 2 MiB at a time, or kept (page_pool.h)
  std::vector<uint32_t> prim_ids;

  std::size_t bytes() const {
    return nodes.size() * sizeof(BvhNode) + prim_ids.size() * sizeof(uint32_t);
  }
};

/* No builder makes a tree deeper than this (root at depth 0), so traversal stacks are fixed:
   below depth kMedianDepth the SAH builders split at the object median, which halves the count,
   and LBVH's 30 code bits plus halving runs of equal codes stay under it too. */
inline constexpr int kBvhMaxDepth = 64;
inline constexpr int kMedianDepth = 32;

struct BvhConfig {
  /* Every node of at most this many primitives is a leaf, and no leaf holds more (1 to
     kMaxLeafSize). Leaves are not ended earlier by the SAH's leaf cost: with quality.h's
     constants (a box test and a sphere test cost 1 each) it splits nearly every pair, which
     doubles the node count and traces slower here (30 MB instead of 12 MB of nodes at 10^6).
     Eight by default: a packet (packet.h) tests a leaf's spheres a SIMD step each, so fewer,
     fuller leaves trace faster (at 10^6, 31 ms against 36 ms with four), and Embree's cost model
     charges a block of up to eight spheres once (bvh/wide/quality.h). A builder that fixes its
     leaves (BvhBuilderInfo::fixed_leaf_size) ignores it. */
  uint32_t max_leaf_size = 8;
  /* Centroid bins per axis of the binned SAH builder (8 to 32); the others ignore it. */
  uint32_t bins = 16;
  /* Threads the SAH builders build with, a node's two subtrees at once; the same tree for any
     count. LBVH and homework_bvh ignore it. */
  int threads = 1;

  static constexpr uint32_t kMaxLeafSize = 16;
  static constexpr uint32_t kMinBins = 8, kMaxBins = 32;
};

using BvhBuildFn = Bvh (*)(std::span<const Aabb> boxes, const BvhConfig& config);

struct BvhBuilderInfo {
  std::string_view name;
  std::string_view description;
  BvhBuildFn build;
  /* The builder's working memory a primitive at its peak, beside its input and its Bvh: what a
     memory estimate made before building must allow for. */
  uint32_t scratch_bytes_per_prim;
  /* The size of every leaf where the builder fixes it, whatever BvhConfig::max_leaf_size says
     (the homework's tree: 1); 0 where max_leaf_size bounds the leaves. */
  uint32_t fixed_leaf_size = 0;
};

/* sah_binned, sah_sweep, sah_hybrid, lbvh, homework_bvh. */
std::span<const BvhBuilderInfo> bvh_builders();
/* The builder with this name, or nullptr. */
const BvhBuilderInfo* find_bvh_builder(std::string_view name);

/* One file each. At most 2^30 primitives (Node::kMaxPrims, as the homework tree). */
Bvh build_sah_binned(std::span<const Aabb> boxes, const BvhConfig& config);
Bvh build_sah_sweep(std::span<const Aabb> boxes, const BvhConfig& config);
/* Binned SAH at the nodes of 2^12 primitives or more, sweep SAH below. */
Bvh build_sah_hybrid(std::span<const Aabb> boxes, const BvhConfig& config);
Bvh build_lbvh(std::span<const Aabb> boxes, const BvhConfig& config);
/* The homework builder's tree (homework/build.h's "homework": quickselect median splits, cutoff
   8, axes cycling x, y, z; one primitive a leaf) converted to a Bvh (homework_bvh.h), so that the
   explicit BVHs' traversals trace it too. Ignores the config. */
Bvh build_homework_bvh(std::span<const Aabb> boxes, const BvhConfig& config);

}  // namespace bvhlab
