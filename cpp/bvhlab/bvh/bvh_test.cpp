#include "bvhlab/bvh/bvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "bvhlab/scene/scene_family.h"
#include "bvhlab/testing/bvh_testing.h"
#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

class BvhBuilders : public testing::TestWithParam<uint32_t> {};

INSTANTIATE_TEST_SUITE_P(SceneSizes, BvhBuilders,
                         testing::Values(1, 2, 3, 7, 8, 9, 1000, 1023, 1025, 4096));

TEST_P(BvhBuilders, EveryTreeIsValid) {
  const Scene scene = make_uniform_scene(GetParam());
  const std::vector<Aabb> boxes = test::sphere_boxes(scene.spheres);
  for (const BvhBuilderInfo& b : bvh_builders()) {
    for (const BvhConfig& config : test::test_configs()) {
      const std::string what = std::string(b.name) + " leaf " +
                               std::to_string(config.max_leaf_size) + " bins " +
                               std::to_string(config.bins);
      test::expect_valid(b.build(boxes, config), boxes, config, what);
    }
  }
}

TEST(BvhBuilders, RegistryNamesThem) {
  ASSERT_EQ(bvh_builders().size(), 5u);
  for (const char* name : {"sah_binned", "sah_sweep", "sah_hybrid", "lbvh", "homework_bvh"})
    EXPECT_NE(find_bvh_builder(name), nullptr) << name;
  EXPECT_EQ(find_bvh_builder("homework"), nullptr);
}

TEST(BvhBuilders, SameInputSameTree) {
  const std::vector<Aabb> boxes = test::sphere_boxes(make_uniform_scene(1000).spheres);
  for (const BvhBuilderInfo& b : bvh_builders()) {
    const Bvh x = b.build(boxes, {}), y = b.build(boxes, {});
    ASSERT_EQ(x.prim_ids, y.prim_ids) << b.name;
    ASSERT_EQ(x.nodes.size(), y.nodes.size()) << b.name;
    for (std::size_t i = 0; i < x.nodes.size(); ++i)
      ASSERT_TRUE(x.nodes[i].first == y.nodes[i].first && x.nodes[i].count == y.nodes[i].count)
          << b.name;
  }
}

/* Thin boxes at x = 2^-k, k = 0 to 119 over and over: centroids spread over 36 orders of
   magnitude, where a split may cut off a handful (a leaf beside a large sibling). */
std::vector<Aabb> geometric_boxes(int n) {
  std::vector<Aabb> boxes;
  for (int i = 0; i < n; ++i) {
    const float x = std::ldexp(1.0f, -(i % 120));
    boxes.push_back({{x, 0, 0}, {x * 1.01f, 0.01f, 0.01f}});
  }
  return boxes;
}

// A node's two subtrees built on other threads are laid out as one thread lays them out: the SAH
// builders (the others ignore the count), small trees whose parallel part ends in leaves, trees
// split below the parallel grain too, and trees whose sorts and top sweeps are cut between
// threads (sah_sweep's sweeps from 2^14 primitives, its sorts from 2^15, sah_hybrid's binned
// nodes from 2^14), with equal costs on both sides of the cut.
TEST(BvhBuilders, TheSameTreeOnAnyThreadCount) {
  std::vector<std::pair<std::string, std::vector<Aabb>>> inputs;
  for (const SceneFamily& family : scene_families())
    for (const uint32_t n : {1u, 2u, 3u, 9u, 33u, 5000u, 20000u, 70000u})
      inputs.emplace_back(std::string(family.name) + " " + std::to_string(n),
                          test::sphere_boxes(make_scene(family, n).spheres));
  inputs.emplace_back("equal boxes",
                      std::vector<Aabb>(40000, Aabb{{0.5f, 0.5f, 0.5f}, {0.6f, 0.6f, 0.6f}}));
  inputs.emplace_back("geometric progression", geometric_boxes(40000));
  for (const auto& [input, boxes] : inputs)
    for (const char* name : {"sah_binned", "sah_sweep", "sah_hybrid"})
      for (BvhConfig config : test::test_configs()) {
        const BvhBuilderInfo& b = *find_bvh_builder(name);
        const Bvh one = b.build(boxes, config);
        for (const int threads : {2, 3, 4, 8}) {
          config.threads = threads;
          const Bvh many = b.build(boxes, config);
          ASSERT_EQ(many.prim_ids, one.prim_ids) << name << " " << input << " " << threads;
          ASSERT_EQ(many.nodes.size(), one.nodes.size()) << name << " " << input << " " << threads;
          for (std::size_t i = 0; i < one.nodes.size(); ++i)
            ASSERT_TRUE(many.nodes[i].first == one.nodes[i].first &&
                        many.nodes[i].count == one.nodes[i].count &&
                        std::memcmp(&many.nodes[i].box, &one.nodes[i].box, sizeof(Aabb)) == 0)
                << name << " " << input << ", " << threads << " threads, node " << i;
        }
      }
}

// Equal boxes leave no centroid extent to bin or sort by: every builder must fall back to
// median splits and still respect the leaf size and the depth bound.
TEST(BvhBuilders, IdenticalBoxesStillSplit) {
  for (const std::size_t n : {3000, 20000}) {  // 20000: above where sah_hybrid bins a node
    const std::vector<Aabb> boxes(n, Aabb{{0.5f, 0.5f, 0.5f}, {0.6f, 0.6f, 0.6f}});
    for (const BvhBuilderInfo& b : bvh_builders())
      for (const BvhConfig& config : test::test_configs())
        test::expect_valid(b.build(boxes, config), boxes, config,
                           std::string(b.name) + " " + std::to_string(n));
  }
}

// Boxes in a long geometric progression drive SAH towards one primitive a level; the median
// fallback below kMedianDepth must keep the tree within kBvhMaxDepth.
TEST(BvhBuilders, DepthStaysBounded) {
  const std::vector<Aabb> boxes = geometric_boxes(20000);  // above where sah_hybrid bins a node
  for (const BvhBuilderInfo& b : bvh_builders())
    test::expect_valid(b.build(boxes, {}), boxes, {}, std::string(b.name));
}

TEST(BvhBuilders, EmptyInputGivesEmptyTree) {
  for (const BvhBuilderInfo& b : bvh_builders()) {
    const Bvh bvh = b.build({}, {});
    EXPECT_TRUE(bvh.nodes.empty() && bvh.prim_ids.empty()) << b.name;
  }
}

// Every node of at most max_leaf_size primitives is a leaf: each leaf's parent has more. Where
// the builder fixes its leaves, every leaf has that size.
TEST(BvhBuilders, LeavesAreAsLargeAsAllowed) {
  const std::vector<Aabb> boxes = test::sphere_boxes(make_uniform_scene(4096).spheres);
  for (const BvhBuilderInfo& b : bvh_builders()) {
    EXPECT_EQ(b.build(boxes, {1, 16}).nodes.size(), 2 * boxes.size() - 1) << b.name;
    const Bvh bvh = b.build(boxes, {4, 16});
    for (const BvhNode& n : bvh.nodes) {
      if (b.fixed_leaf_size != 0) {
        if (n.is_leaf()) {
          ASSERT_EQ(n.count, b.fixed_leaf_size) << b.name;
        }
        continue;
      }
      if (n.is_leaf()) continue;
      const BvhNode &l = bvh.nodes[n.first], &r = bvh.nodes[n.first + 1];
      const auto size = [&](const BvhNode& c) { return c.is_leaf() ? c.count : 5u; };
      ASSERT_GT(size(l) + size(r), 4u) << b.name;
    }
  }
}

}  // namespace
}  // namespace bvhlab
