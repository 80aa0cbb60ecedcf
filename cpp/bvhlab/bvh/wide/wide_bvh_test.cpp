#include "bvhlab/bvh/wide/wide_bvh.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bvhlab/bvh/wide/kernels.h"
#include "bvhlab/bvh/wide/traverse.h"
#include "bvhlab/geom/slab.h"
#include "bvhlab/testing/bvh_testing.h"
#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

/* Every primitive in exactly one leaf lane, every node reached once, each lane's box holding
   its subtree, unused lanes inverted and at the end, and no interior node with a single child. */
void expect_valid_wide(const WideBvh& w, const Bvh& bvh, std::span<const Aabb> boxes,
                       const std::string& what) {
  ASSERT_FALSE(w.nodes.empty()) << what;
  ASSERT_EQ(w.prim_ids, bvh.prim_ids) << what;
  std::vector<int> seen(boxes.size(), 0), reached(w.nodes.size(), 0);
  std::vector<uint32_t> stack{0};
  while (!stack.empty()) {
    const uint32_t at = stack.back();
    stack.pop_back();
    ASSERT_EQ(reached[at]++, 0) << what;
    const WideNode& node = w.nodes[at];
    int used = 0;
    for (int lane = 0; lane < kWidth; ++lane) {
      if (!node.used(lane)) {
        for (int row = 0; row < 6; ++row)
          ASSERT_EQ(node.bounds[row][lane], row < 3 ? INFINITY : -INFINITY) << what;
        continue;
      }
      ASSERT_EQ(used++, lane) << what << ": unused lanes must come last";
      const Aabb box = node.box(lane);
      if (node.count[lane] > 0) {
        for (uint32_t i = node.ref[lane]; i < node.ref[lane] + node.count[lane]; ++i) {
          ++seen[w.prim_ids[i]];
          ASSERT_TRUE(box.contains(boxes[w.prim_ids[i]])) << what;
        }
      } else {
        ASSERT_GT(node.ref[lane], at) << what;
        ASSERT_LT(node.ref[lane], w.nodes.size()) << what;
        const WideNode& child = w.nodes[node.ref[lane]];
        for (int l = 0; l < kWidth; ++l)
          ASSERT_TRUE(!child.used(l) || box.contains(child.box(l))) << what;
        stack.push_back(node.ref[lane]);
      }
    }
    ASSERT_TRUE(used >= 2 || bvh.nodes.size() == 1) << what;
  }
  for (int s : seen) ASSERT_EQ(s, 1) << what;
  for (int r : reached) ASSERT_EQ(r, 1) << what;
}

class WideBvhs : public testing::TestWithParam<uint32_t> {};

INSTANTIATE_TEST_SUITE_P(SceneSizes, WideBvhs,
                         testing::Values(1, 2, 3, 7, 8, 9, 1000, 1023, 1025, 4096));

TEST_P(WideBvhs, CollapseIsValid) {
  const std::vector<Aabb> boxes = test::sphere_boxes(make_uniform_scene(GetParam()).spheres);
  for (const BvhBuilderInfo& b : bvh_builders()) {
    for (const BvhConfig& config : test::test_configs()) {
      const Bvh bvh = b.build(boxes, config);
      expect_valid_wide(collapse_to_wide(bvh), bvh, boxes,
                        std::string(b.name) + " leaf " + std::to_string(config.max_leaf_size));
    }
  }
}

// Large trees fill their nodes: with one sphere a leaf, at least 3 children a node on average
// (8 for full nodes; subtrees of fewer than 8 leaves at the bottom make smaller ones).
TEST(WideBvhs, NodesAreMostlyFull) {
  const std::vector<Aabb> boxes = test::sphere_boxes(make_uniform_scene(4096).spheres);
  const Bvh bvh = build_sah_binned(boxes, {1, 16});
  const WideBvh w = collapse_to_wide(bvh);
  EXPECT_LT(w.nodes.size(), boxes.size() / 3);
}

/* A random box, sometimes flat on an axis, sometimes unused (inverted infinite). */
void random_lane(SplitMix64& rng, WideNode& node, int lane) {
  if (rng.next() % 8 == 0) {
    for (int row = 0; row < 6; ++row) node.bounds[row][lane] = row < 3 ? INFINITY : -INFINITY;
    node.ref[lane] = WideNode::kEmptyLane;
    return;
  }
  for (int a = 0; a < 3; ++a) {
    const float x = test::uniform(rng, 0, 1),
                y = rng.next() % 6 == 0 ? x : test::uniform(rng, 0, 1);
    node.bounds[a][lane] = std::min(x, y);
    node.bounds[a + 3][lane] = std::max(x, y);
  }
  node.ref[lane] = 0;
}

// Every node test answers as SlabWilliams does for each lane's box, bit for bit, including rays
// with +0 and -0 components from origins on the boxes' planes (the 0 * inf = NaN cases).
TEST(WideKernels, MatchTheScalarWilliamsTest) {
  SplitMix64 rng(7);
  for (int trial = 0; trial < 4000; ++trial) {
    WideNode node{};
    for (int lane = 0; lane < kWidth; ++lane) random_lane(rng, node, lane);
    node.ref[0] = 0;  // lane 0 is always used
    for (int a = 0; a < 3; ++a) node.bounds[a][0] = 0.25f, node.bounds[a + 3][0] = 0.75f;
    Ray ray{test::uniform_point(rng, -1, 2), test::random_direction(rng)};
    if (trial % 2 == 0) {
      ray.dir = test::axis_direction(rng, int(rng.next() % 3), rng.next() % 2 ? 1.0f : -1.0f);
      int lane = int(rng.next() % kWidth);
      while (!node.used(lane)) lane = (lane + 1) % kWidth;  // an origin on an unused lane's
      for (int a = 0; a < 3; ++a)                           // planes would be infinite
        if (rng.next() % 2 == 0) ray.origin[a] = node.bounds[a + 3 * int(rng.next() % 2)][lane];
    }
    if (trial % 5 == 0) ray.tmax = test::uniform(rng, 0, 2);
    const RayInv inv(ray);
    const WideRay wr(inv);
    std::vector<float> want_dist;
    std::vector<uint32_t> want_lane;
    for (int lane = 0; lane < kWidth; ++lane) {
      const float e = SlabWilliams::entry(node.box(lane), inv, ray.tmin, ray.tmax);
      if (e != kMissed) want_dist.push_back(e), want_lane.push_back(uint32_t(lane));
      // An unused lane must miss whatever the ray.
      if (!node.used(lane)) {
        ASSERT_EQ(e, kMissed);
      }
    }
    const auto check = [&](const char* name, auto test) {
      float dist[kWidth];
      uint32_t lanes[kWidth];
      const int k = test(node, wr, ray.tmin, ray.tmax, dist, lanes);
      ASSERT_EQ(std::size_t(k), want_dist.size()) << name << " trial " << trial;
      for (int i = 0; i < k; ++i) {
        ASSERT_EQ(lanes[i], want_lane[i]) << name << " trial " << trial;
        ASSERT_EQ(std::bit_cast<uint32_t>(dist[i]), std::bit_cast<uint32_t>(want_dist[i]))
            << name << " trial " << trial;
      }
    };
    check("scalar", WideScalar::test);
    if (find_wide_traversal("wide8_avx2")->supported()) check("avx2", WideAvx2::test);
    if (find_wide_traversal("wide8_avx512")->supported()) check("avx512", WideAvx512::test);
  }
}

}  // namespace
}  // namespace bvhlab
