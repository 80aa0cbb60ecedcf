#include "bvhlab/bvh/wide/wide_bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "bvhlab/bvh/wide/kernels.h"
#include "bvhlab/geom/reference.h"
#include "bvhlab/geom/slab.h"
#include "bvhlab/testing/bvh_testing.h"
#include "bvhlab/testing/testing.h"
#include "bvhlab/util/cpu_features.h"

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

/* A node test and whether this CPU can run it. */
struct WideKernel {
  const char* name;
  bool (*supported)();
  int (*test)(const WideNode&, const WideRay&, float tmin, float tmax, float* dist,
              uint32_t* lanes);
};

void PrintTo(const WideKernel& kernel, std::ostream* out) {
  *out << kernel.name;
}

class WideKernels : public testing::TestWithParam<WideKernel> {
 protected:
  void SetUp() override {
    if (!GetParam().supported())
      GTEST_SKIP() << "this CPU lacks the instructions of the " << GetParam().name << " kernel";
  }
};

INSTANTIATE_TEST_SUITE_P(InstructionSets, WideKernels,
                         testing::Values(WideKernel{"scalar", cpu_has_any, WideScalar::test},
                                         WideKernel{"avx2", cpu_has_avx2, WideAvx2::test},
                                         WideKernel{"avx512", cpu_has_avx512, WideAvx512::test}),
                         [](const testing::TestParamInfo<WideKernel>& info) {
                           return std::string(info.param.name);
                         });

/* A node with random lanes (lane 0 always used) and a ray at it; every other ray is parallel to
   an axis from an origin on some of a used lane's planes (the 0 * inf = NaN cases). */
struct NodeAndRay {
  WideNode node{};
  Ray ray;
};
NodeAndRay random_node_and_ray(SplitMix64& rng, int trial) {
  NodeAndRay c;
  WideNode& node = c.node;
  for (int lane = 0; lane < kWidth; ++lane) random_lane(rng, node, lane);
  node.ref[0] = 0;
  for (int a = 0; a < 3; ++a) node.bounds[a][0] = 0.25f, node.bounds[a + 3][0] = 0.75f;
  c.ray = {test::uniform_point(rng, -1, 2), test::random_direction(rng)};
  if (trial % 2 == 0) {
    c.ray.dir = test::axis_direction(rng, int(rng.next() % 3), rng.next() % 2 ? 1.0f : -1.0f);
    int lane = int(rng.next() % kWidth);
    while (!node.used(lane)) lane = (lane + 1) % kWidth;  // an unused lane's planes are infinite
    for (int a = 0; a < 3; ++a)
      if (rng.next() % 2 == 0) c.ray.origin[a] = node.bounds[a + 3 * int(rng.next() % 2)][lane];
  }
  if (trial % 5 == 0) c.ray.tmax = test::uniform(rng, 0, 2);
  return c;
}

/* The hit lanes and their entries, in lane order, as the kernel returns them. */
struct LaneHits {
  std::vector<uint32_t> lanes;
  std::vector<float> entries;
};
LaneHits run(const WideKernel& kernel, const NodeAndRay& c) {
  const RayInv inv(c.ray);
  float dist[kWidth];
  uint32_t lanes[kWidth];
  const int k = kernel.test(c.node, WideRay(inv), c.ray.tmin, c.ray.tmax, dist, lanes);
  EXPECT_TRUE(k >= 0 && k <= kWidth);
  return {{lanes, lanes + k}, {dist, dist + k}};
}

// Every lane against the closed box's entry in double precision, dividing by the direction
// (reference.h): the same hits and entries to float precision, except where the double interval
// is within 1e-5 of empty (a grazing ray, which rounding may decide either way); unused lanes
// never.
TEST_P(WideKernels, AgreeWithTheDoublePrecisionBoxEntry) {
  SplitMix64 rng(11);
  int decided = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const NodeAndRay c = random_node_and_ray(rng, trial);
    const LaneHits got = run(GetParam(), c);
    for (std::size_t i = 0; i < got.lanes.size(); ++i) {
      ASSERT_LT(got.lanes[i], uint32_t(kWidth)) << "trial " << trial;
      ASSERT_TRUE(c.node.used(int(got.lanes[i]))) << "trial " << trial << ": an unused lane hit";
      if (i > 0) {
        ASSERT_LT(got.lanes[i - 1], got.lanes[i]) << "trial " << trial;
      }
    }
    for (int lane = 0; lane < kWidth; ++lane) {
      if (!c.node.used(lane)) continue;
      const RefBoxEntry want = box_entry_double(c.node.box(lane), c.ray, c.ray.tmin, c.ray.tmax);
      if (std::abs(want.hi - want.lo) < 1e-5) continue;
      ++decided;
      const auto at = std::find(got.lanes.begin(), got.lanes.end(), uint32_t(lane));
      const bool hit = at != got.lanes.end();
      ASSERT_EQ(hit, want.entry != kInfD) << "trial " << trial << " lane " << lane;
      if (hit) {
        const double entry = got.entries[std::size_t(at - got.lanes.begin())];
        ASSERT_NEAR(entry, want.entry, 1e-5 * (1 + std::abs(want.entry)))
            << "trial " << trial << " lane " << lane;
      }
    }
  }
  EXPECT_GT(decided, 4000 * 6);  // nearly every used lane was checked
}

// The design promise: each SIMD kernel returns what the scalar Williams test (slab.h) gives
// each lane's box, bit for bit, so that every traversal finds the same hit and t.
TEST_P(WideKernels, MatchTheScalarWilliamsTestBitForBit) {
  SplitMix64 rng(7);
  for (int trial = 0; trial < 4000; ++trial) {
    const NodeAndRay c = random_node_and_ray(rng, trial);
    const RayInv inv(c.ray);
    LaneHits want;
    for (int lane = 0; lane < kWidth; ++lane) {
      const float e = SlabWilliams::entry(c.node.box(lane), inv, c.ray.tmin, c.ray.tmax);
      if (e != kMissed) want.lanes.push_back(uint32_t(lane)), want.entries.push_back(e);
    }
    const LaneHits got = run(GetParam(), c);
    ASSERT_EQ(got.lanes, want.lanes) << "trial " << trial;
    for (std::size_t i = 0; i < got.entries.size(); ++i)
      ASSERT_EQ(std::bit_cast<uint32_t>(got.entries[i]), std::bit_cast<uint32_t>(want.entries[i]))
          << "trial " << trial;
  }
}

}  // namespace
}  // namespace bvhlab
