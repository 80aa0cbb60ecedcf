#pragma once
// Test-only helpers for the explicit BVHs: a structural check of a Bvh, the configurations the
// tests build, and rays that stress culling.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/testing/testing.h"

namespace bvhlab::test {

/* Every primitive in exactly one leaf, every node reached once, children after parents, boxes
   holding their children and primitives, leaves of 1 to max_leaf_size, depth <= kBvhMaxDepth,
   and each subtree a contiguous run of prim_ids. */
inline void expect_valid(const Bvh& bvh, std::span<const Aabb> boxes, const BvhConfig& config,
                         const std::string& what) {
  ASSERT_FALSE(bvh.nodes.empty()) << what;
  ASSERT_EQ(bvh.prim_ids.size(), boxes.size()) << what;
  std::vector<int> seen(boxes.size(), 0), reached(bvh.nodes.size(), 0);
  struct Visit {
    uint32_t node;
    int depth;
    uint32_t lo, hi;  // the run of prim_ids the node must cover exactly
  };
  std::vector<Visit> stack{{0, 0, 0, uint32_t(boxes.size())}};
  while (!stack.empty()) {
    const Visit v = stack.back();
    stack.pop_back();
    ASSERT_LT(v.node, bvh.nodes.size()) << what;
    ASSERT_EQ(reached[v.node]++, 0) << what << " node " << v.node << " reached twice";
    ASSERT_LE(v.depth, kBvhMaxDepth) << what;
    const BvhNode& n = bvh.nodes[v.node];
    if (n.is_leaf()) {
      ASSERT_LE(n.count, config.max_leaf_size) << what;
      ASSERT_EQ(n.first, v.lo) << what;
      ASSERT_EQ(n.first + n.count, v.hi) << what;
      for (uint32_t i = n.first; i < n.first + n.count; ++i) {
        ASSERT_LT(bvh.prim_ids[i], boxes.size()) << what;
        ++seen[bvh.prim_ids[i]];
        ASSERT_TRUE(n.box.contains(boxes[bvh.prim_ids[i]])) << what << " leaf " << v.node;
      }
      continue;
    }
    ASSERT_GT(n.first, v.node) << what;
    ASSERT_LT(n.first + 1, bvh.nodes.size()) << what;
    const BvhNode &l = bvh.nodes[n.first], &r = bvh.nodes[n.first + 1];
    ASSERT_TRUE(n.box.contains(l.box) && n.box.contains(r.box)) << what << " node " << v.node;
    // The left child's run ends where the right one's begins: found from the leftmost leaf.
    uint32_t split = n.first + 1;
    while (!bvh.nodes[split].is_leaf()) split = bvh.nodes[split].first;
    const uint32_t mid = bvh.nodes[split].first;
    ASSERT_TRUE(v.lo < mid && mid < v.hi) << what << " node " << v.node;
    stack.push_back({n.first, v.depth + 1, v.lo, mid});
    stack.push_back({n.first + 1, v.depth + 1, mid, v.hi});
  }
  for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], 1) << what << " prim " << i;
  for (std::size_t i = 0; i < reached.size(); ++i)
    ASSERT_EQ(reached[i], 1) << what << " node " << i;
}

/* The configurations every builder is tested with: the default, one sphere a leaf with the
   fewest bins, the largest leaves with the most bins. */
inline std::vector<BvhConfig> test_configs() {
  return {BvhConfig{}, BvhConfig{1, 8}, BvhConfig{16, 32}};
}

}  // namespace bvhlab::test
