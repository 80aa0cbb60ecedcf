#include "bvhlab/bvh/wide/quality.h"

#include <gtest/gtest.h>

#include "bvhlab/testing/bvh_testing.h"
#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

WideBvh wide_tree(uint32_t n, uint32_t max_leaf) {
  const std::vector<Aabb> boxes = test::sphere_boxes(make_uniform_scene(n).spheres);
  return collapse_to_wide(build_sah_binned(boxes, BvhConfig{max_leaf, 16}));
}

// A root with a single leaf child: the root's visit plus the leaf's blocks, both of the root's
// area.
TEST(EmbreeScaleSah, OneLeafCostsTheRootAndItsBlocks) {
  EXPECT_DOUBLE_EQ(embree_scale_sah(wide_tree(1, 4)), 2.0);
  EXPECT_DOUBLE_EQ(embree_scale_sah(wide_tree(8, 16)), 2.0);  // eight spheres: one block
  EXPECT_DOUBLE_EQ(embree_scale_sah(wide_tree(9, 16)), 3.0);  // nine: two blocks
  EXPECT_EQ(embree_scale_sah(WideBvh{}), 0.0);
}

// Sixteen spheres in leaves of one: a root of up to eight lanes, each a leaf or a node of leaves.
TEST(EmbreeScaleSah, SumsEveryChildsAreaOverTheRoots) {
  const WideBvh w = wide_tree(16, 1);
  Aabb root = Aabb::empty();
  for (int lane = 0; lane < kWidth; ++lane)
    if (w.nodes[0].used(lane)) root = merge(root, w.nodes[0].box(lane));
  double sum = root.half_area();
  for (const WideNode& node : w.nodes)
    for (int lane = 0; lane < kWidth; ++lane)
      if (node.used(lane)) sum += node.box(lane).half_area();  // one block or one node each
  EXPECT_NEAR(embree_scale_sah(w), sum / root.half_area(), 1e-9);
  EXPECT_GT(embree_scale_sah(w), 1.0 + 16.0 / 16);  // more than the root and any one sphere
}

}  // namespace
}  // namespace bvhlab
