#include "bvhlab/bvh/quality.h"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "bvhlab/homework/build.h"
#include "bvhlab/homework/quality.h"
#include "bvhlab/testing/bvh_testing.h"
#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

// The homework tree, converted, has the SAH cost quality.h computes for it.
TEST(BvhQuality, HomeworkTreeAgreesWithQualityH) {
  for (const uint32_t n : {1u, 2u, 7u, 1000u, 1025u}) {
    const test::TestScene s(n);
    const Bvh bvh = bvh_of_complete_tree(s.trees[0].nodes, s.leaf_spheres[0]);
    const std::vector<Aabb> boxes = test::sphere_boxes(s.spheres);
    test::expect_valid(bvh, boxes, {1, 16}, "homework as Bvh");
    const BvhQuality q = bvh_quality(bvh, s.spheres, 0);
    EXPECT_NEAR(q.sah_cost, tree_quality(s.trees[0].nodes, s.leaf_spheres[0]).sah_cost,
                1e-9 * q.sah_cost)
        << n;
    EXPECT_EQ(q.leaves, n);
    EXPECT_EQ(q.depth, tree_depth(n));
  }
}

TEST(BvhQuality, ShapeCountsAddUp) {
  const Scene scene = make_uniform_scene(4096);
  const std::vector<Aabb> boxes = test::sphere_boxes(scene.spheres);
  for (const BvhBuilderInfo& b : bvh_builders()) {
    const Bvh bvh = b.build(boxes, {});
    const BvhQuality q = bvh_quality(bvh, scene.spheres, 1000);
    EXPECT_EQ(q.nodes, bvh.nodes.size());
    EXPECT_EQ(q.nodes, 2 * q.leaves - 1);
    EXPECT_EQ(std::accumulate(q.leaf_sizes.begin(), q.leaf_sizes.end(), uint64_t{0}), q.leaves);
    uint64_t prims = 0;
    for (std::size_t k = 0; k < q.leaf_sizes.size(); ++k) prims += k * q.leaf_sizes[k];
    EXPECT_EQ(prims, boxes.size());
    EXPECT_LE(q.leaf_sizes.size(), BvhConfig{}.max_leaf_size + 1u);
    EXPECT_DOUBLE_EQ(q.bytes_per_sphere, (32.0 * double(q.nodes) + 4 * 4096) / 4096);
    EXPECT_GT(q.depth, 8);
    EXPECT_GT(q.epo, 0);
  }
}

// By hand: a root over [0,4]x[0,1]x[0,1] (half area 4 + 1 + 4 = 9) with a leaf of three
// spheres in [0,1]^3 (half area 3) and one of two in [3,4]x[0,1]^2 (3): (9 + 3 * 3 + 2 * 3) / 9.
TEST(BvhQuality, HandBuiltTree) {
  std::vector<Sphere> spheres;
  for (int i = 0; i < 5; ++i) spheres.push_back({{i < 3 ? 0.5f : 3.5f, 0.5f, 0.5f}, 0.5f});
  const Bvh bvh{{{{{0, 0, 0}, {4, 1, 1}}, 1, 0},
                 {{{0, 0, 0}, {1, 1, 1}}, 0, 3},
                 {{{3, 0, 0}, {4, 1, 1}}, 3, 2}},
                {0, 1, 2, 3, 4}};
  const BvhQuality q = bvh_quality(bvh, spheres, 0);
  EXPECT_DOUBLE_EQ(q.sah_cost, (9.0 + 3 * 3 + 2 * 3) / 9);
  EXPECT_EQ(q.nodes, 3u);
  EXPECT_EQ(q.leaves, 2u);
  EXPECT_EQ(q.depth, 1);
  EXPECT_EQ(q.leaf_sizes, (std::vector<uint64_t>{0, 0, 1, 1}));
  EXPECT_DOUBLE_EQ(q.bytes_per_sphere, (3 * 32.0 + 5 * 4) / 5);
  EXPECT_EQ(q.epo_samples, 0u);
}

// Six touching unit spheres along x as the homework tree: the root (12x2x2, half area 52), its
// left (8x2x2: 36), three pairs (4x2x2: 20) and six leaves (2x2x2: 12), as a Bvh of one sphere
// a leaf: (52 + 36 + 3 * 20 + 6 * 12) / 52, three levels deep.
TEST(BvhQuality, HomeworkTreeAsABvhByHand) {
  std::vector<Sphere> spheres;
  for (int i = 0; i < 6; ++i) spheres.push_back({{2.0f * float(i), 0, 0}, 1});
  const test::TestScene s(spheres);
  const Bvh bvh = bvh_of_complete_tree(s.trees[0].nodes, s.leaf_spheres[0]);
  const BvhQuality q = bvh_quality(bvh, s.spheres, 0);
  EXPECT_DOUBLE_EQ(q.sah_cost, (52.0 + 36 + 3 * 20 + 6 * 12) / 52);
  EXPECT_EQ(q.nodes, 11u);
  EXPECT_EQ(q.depth, 3);
  EXPECT_EQ(q.leaf_sizes, (std::vector<uint64_t>{0, 6}));
}

// Spheres far apart: no node's box holds a sphere of another subtree, so EPO is 0; a root leaf
// has no other subtree at all.
TEST(BvhQuality, EpoIsZeroWithoutOverlap) {
  std::vector<Sphere> spheres;
  for (int i = 0; i < 64; ++i)
    spheres.push_back({{float(i % 4) * 10, float(i / 4 % 4) * 10, float(i / 16) * 10}, 1});
  const std::vector<Aabb> boxes = test::sphere_boxes(spheres);
  for (const BvhBuilderInfo& b : bvh_builders()) {
    EXPECT_EQ(bvh_quality(b.build(boxes, {1, 16}), spheres, 5000).epo, 0) << b.name;
    EXPECT_EQ(bvh_quality(b.build(boxes, {4, 16}), spheres, 5000).epo, 0) << b.name;
  }
  const Bvh one = build_sah_binned(std::span(boxes).first(3), {4, 16});
  EXPECT_EQ(bvh_quality(one, std::span(spheres).first(3), 1000).epo, 0);
}

// Two concentric spheres in separate leaves: the inner one lies wholly inside the outer leaf's
// box, so a sample on it adds that leaf's cost (1) and a sample on the outer adds nothing; the
// inner's share of the surface is 1/(1 + 4) for radii 1 and 2.
TEST(BvhQuality, EpoCountsForeignSurfaceInsideABox) {
  const std::vector<Sphere> spheres{{{0, 0, 0}, 2}, {{0, 0, 0}, 1}};
  const Bvh bvh{{{{{-2, -2, -2}, {2, 2, 2}}, 1, 0},
                 {{{-2, -2, -2}, {2, 2, 2}}, 0, 1},
                 {{{-1, -1, -1}, {1, 1, 1}}, 1, 1}},
                {0, 1}};
  const BvhQuality q = bvh_quality(bvh, spheres, 1 << 16);
  EXPECT_NEAR(q.epo, 0.2, 4 * q.epo_stderr);
  EXPECT_GT(q.epo_stderr, 0);
}

// SAH builders make cheaper trees than the homework's median splits; the exact sweep is at
// least as good as binning, up to a small margin (greedy top-down choices can differ).
TEST(BvhQuality, SahBuildersBeatTheHomeworkTree) {
  const test::TestScene s(4096);
  const double homework =
      bvh_quality(bvh_of_complete_tree(s.trees[0].nodes, s.leaf_spheres[0]), s.spheres, 0).sah_cost;
  const std::vector<Aabb> boxes = test::sphere_boxes(s.spheres);
  const double binned = bvh_quality(build_sah_binned(boxes, {1, 16}), s.spheres, 0).sah_cost;
  const double sweep = bvh_quality(build_sah_sweep(boxes, {1, 16}), s.spheres, 0).sah_cost;
  EXPECT_LT(binned, homework);
  EXPECT_LT(sweep, binned * 1.02);
}

// The hybrid bins only its nodes of 2^12 primitives or more, whose splits binning approximates
// best: its tree costs nearly what the exact sweep's does, and less than binning throughout.
TEST(BvhQuality, TheHybridIsNearlyTheSweep) {
  const test::TestScene s(40000);
  const std::vector<Aabb> boxes = test::sphere_boxes(s.spheres);
  const BvhConfig config{8, 16};
  const double binned = bvh_quality(build_sah_binned(boxes, config), s.spheres, 0).sah_cost;
  const double sweep = bvh_quality(build_sah_sweep(boxes, config), s.spheres, 0).sah_cost;
  const double hybrid = bvh_quality(build_sah_hybrid(boxes, config), s.spheres, 0).sah_cost;
  EXPECT_NE(hybrid, sweep);  // its top is binned
  EXPECT_LT(hybrid, sweep * 1.005);
  EXPECT_LT(hybrid, binned);
}

}  // namespace
}  // namespace bvhlab
