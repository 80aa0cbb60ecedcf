#include "bvhlab/bvh/wide/quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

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

/* A wide node whose lanes are `children`: a leaf of `count` primitives, or (count 0) the node
   `ref`. */
struct Child {
  Aabb box;
  uint32_t ref, count;
};
WideNode wide_node(std::initializer_list<Child> children) {
  WideNode node;
  for (int lane = 0; lane < kWidth; ++lane) {
    for (int row = 0; row < 6; ++row) node.bounds[row][lane] = row < 3 ? INFINITY : -INFINITY;
    node.ref[lane] = WideNode::kEmptyLane;
    node.count[lane] = 0;
  }
  int lane = 0;
  for (const Child& c : children) {
    for (int a = 0; a < 3; ++a)
      node.bounds[a][lane] = c.box.lo[a], node.bounds[a + 3][lane] = c.box.hi[a];
    node.ref[lane] = c.ref;
    node.count[lane++] = c.count;
  }
  return node;
}

// By hand: a root over [0,3]x[0,1]x[0,1] (half area 3 + 1 + 3 = 7) with a leaf of 3 spheres in
// [0,1]^3 (half area 3, one block) and a node in [1,3]x[0,1]x[0,1] (half area 5) holding a leaf
// of 9 in [1,2]x[0,1]^2 (3, two blocks) and a leaf of 8 in [2,3]x[0,1]^2 (3, one block):
// (7 + 3 + 5 + 2 * 3 + 3) / 7.
TEST(EmbreeScaleSah, HandBuiltTree) {
  WideBvh w;
  w.nodes.push_back(wide_node({{{{0, 0, 0}, {1, 1, 1}}, 0, 3}, {{{1, 0, 0}, {3, 1, 1}}, 1, 0}}));
  w.nodes.push_back(wide_node({{{{1, 0, 0}, {2, 1, 1}}, 3, 9}, {{{2, 0, 0}, {3, 1, 1}}, 12, 8}}));
  w.prim_ids.resize(20);
  EXPECT_DOUBLE_EQ(embree_scale_sah(w), (7.0 + 3 + 5 + 2 * 3 + 3) / 7);
  // Doubling every length leaves the cost alone: it is a ratio of areas.
  for (WideNode& node : w.nodes)
    for (auto& row : node.bounds)
      for (float& x : row) x *= 2;
  EXPECT_DOUBLE_EQ(embree_scale_sah(w), (7.0 + 3 + 5 + 2 * 3 + 3) / 7);
}

}  // namespace
}  // namespace bvhlab
