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
    EXPECT_DOUBLE_EQ(q.bytes_per_sphere, double(bvh.bytes()) / 4096);
    EXPECT_GT(q.depth, 8);
    EXPECT_GT(q.epo, 0);
  }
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

}  // namespace
}  // namespace bvhlab
