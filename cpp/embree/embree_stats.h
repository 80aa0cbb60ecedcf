#pragma once
// Embree's own statistics of the BVH it built, read from what a verbose device (verbose=2)
// prints at rtcCommitScene; Embree 3 has no API that returns them.
//
// Embree's SAH cost (BVHNStatistics in kernels/bvh/bvh_statistics.cpp) is
//   ( sum over nodes of A(node) + sum over leaves of blocks(leaf) * A(leaf) ) / A(root),
// A the surface area: a cost of 1 per visit of an 8-wide node and 1 per primitive block (up to 8
// spheres) in a leaf. It is not on the same scale as a binary tree's SAH with per-sphere costs.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace bvhlab::embree {

struct TreeStats {
  std::string accel;   /* e.g. "BVH8<curve8v>" */
  std::string builder; /* e.g. "avx::BVH8HairBuilderSAH" */
  uint64_t primitives = 0;
  uint64_t depth = 0;
  double sah = 0;      /* the "total" line's sah */
  double leaf_sah = 0; /* the part of it spent in leaves */
  uint64_t nodes = 0;  /* inner nodes and leaves */
  uint64_t leaves = 0;
  double bytes_per_prim = 0; /* the tree's bytes per sphere, without the vertex buffer */
};

/* The statistics of the first BVH in Embree's verbose output, or nullopt if it has none (or
   Embree's format changed: the parse reads the lines of Embree 3.13). */
std::optional<TreeStats> parse_tree_stats(std::string_view log);

}  // namespace bvhlab::embree
