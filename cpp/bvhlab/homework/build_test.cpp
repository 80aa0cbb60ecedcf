#include "bvhlab/homework/build.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <iterator>
#include <string>
#include <vector>

#include "bvhlab/geom/rng.h"
#include "bvhlab/scene/scene.h"
#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

constexpr uint32_t kSizes[] = {1, 2, 3, 5, 7, 8, 9, 100, 1000, 1023, 1025, 4096};

bool is_longest(const BuilderInfo& b) {
  return b.name == "longest_axis";
}

bool same_box(const Aabb& a, const Aabb& b) {
  return a.lo.x == b.lo.x && a.lo.y == b.lo.y && a.lo.z == b.lo.z && a.hi.x == b.hi.x &&
         a.hi.y == b.hi.y && a.hi.z == b.hi.z;
}

/* Walks the implicit tree over leaves [first, first + n) and checks every interior node against
   what it must be, from the leaves' own boxes (slots keep the primitive, not the leaf's box). */
class TreeChecker {
 public:
  TreeChecker(const CompleteTree& tree, std::span<const Aabb> boxes, bool longest)
      : nodes_(tree.nodes), boxes_(boxes), longest_(longest) {}

  int max_depth = 0;

  Aabb check(uint32_t first, uint32_t n, int depth) {
    max_depth = std::max(max_depth, depth);
    if (n == 1) return boxes_[nodes_[first].prim()];
    const uint32_t left = left_size(n);
    EXPECT_TRUE(std::has_single_bit(left)) << "n=" << n;
    EXPECT_LT(left, n);
    EXPECT_LE(n - left, left) << "the left subtree is the full one";
    const Aabb lbox = check(first, left, depth + 1);
    const Aabb rbox = check(first + left, n - left, depth + 1);
    const Node& node = nodes_[root_of(first, n)];
    EXPECT_TRUE(node.box.contains(lbox) && node.box.contains(rbox)) << "node " << first;
    EXPECT_TRUE(same_box(node.box, merge(lbox, rbox))) << "node " << first << " not the union";
    const int axis = node.split_axis();
    if (longest_) {
      EXPECT_EQ(axis, node.box.longest_axis()) << "node " << first;
    } else {
      EXPECT_EQ(axis, depth % 3) << "node " << first;
    }
    // The homework's partition: every leaf on the left precedes every leaf on the right by
    // (lower corner on the split axis, primitive index).
    if (axis >= 0 && axis < 3) {
      const auto key = [&](uint32_t slot) {
        const uint32_t p = nodes_[slot].prim();
        return std::pair{boxes_[p].lo[axis], p};
      };
      auto left_max = key(first), right_min = key(first + left);
      for (uint32_t i = first; i < first + left; ++i) left_max = std::max(left_max, key(i));
      for (uint32_t i = first + left; i < first + n; ++i) right_min = std::min(right_min, key(i));
      EXPECT_LT(left_max, right_min) << "node " << first << " axis " << axis;
    }
    return node.box;
  }

 private:
  std::span<const Node> nodes_;
  std::span<const Aabb> boxes_;
  bool longest_;
};

void check_tree(const BuilderInfo& builder, std::span<const Aabb> boxes, const BuildConfig& config,
                const std::string& what) {
  SCOPED_TRACE(std::string(builder.name) + " " + what);
  const CompleteTree tree = build_tree(builder, boxes, config);
  ASSERT_EQ(tree.leaf_count(), boxes.size());
  // Every primitive in exactly one leaf.
  std::vector<uint32_t> prims;
  for (const Node& node : tree.nodes) prims.push_back(node.prim());
  std::sort(prims.begin(), prims.end());
  for (uint32_t i = 0; i < prims.size(); ++i) ASSERT_EQ(prims[i], i);
  TreeChecker checker(tree, boxes, is_longest(builder));
  checker.check(0, uint32_t(boxes.size()), 0);
  EXPECT_EQ(checker.max_depth, tree_depth(boxes.size()));
}

bool same_nodes(const CompleteTree& a, const CompleteTree& b) {
  return a.nodes.size() == b.nodes.size() &&
         std::memcmp(a.nodes.data(), b.nodes.data(), a.bytes()) == 0;
}

std::vector<std::size_t> all_cutoffs() {
  std::vector<std::size_t> cutoffs;
  for (std::size_t c = 1; c <= 64; ++c) cutoffs.push_back(c);
  cutoffs.push_back(kMaxCutoff);
  return cutoffs;
}

/* Every builder whose axes cycle, at every cutoff, must build one node array, byte for byte, and
   longest_axis must not depend on the cutoff. */
void expect_builders_agree(std::span<const Aabb> boxes, const std::string& what) {
  SCOPED_TRACE(what);
  const CompleteTree sorted = build_tree(*find_builder("sort"), boxes);
  const CompleteTree longest = build_tree(*find_builder("longest_axis"), boxes);
  for (const BuilderInfo& b : builders()) {
    for (const std::size_t cutoff : all_cutoffs()) {
      const CompleteTree& want = is_longest(b) ? longest : sorted;
      EXPECT_TRUE(same_nodes(build_tree(b, boxes, {cutoff}), want))
          << b.name << ", cutoff " << cutoff;
    }
  }
}

TEST(TreeDepth, IsCeilLog2) {
  EXPECT_EQ(tree_depth(1), 0);
  for (uint64_t n = 2; n <= 5000; ++n) {
    int k = 0;
    while ((uint64_t{1} << k) < n) ++k;
    ASSERT_EQ(tree_depth(n), k) << n;
    ASSERT_EQ(left_size(uint32_t(n)), uint32_t{1} << (k - 1)) << n;
  }
}

TEST(Builders, HomeworkComesFirstAndNamesResolve) {
  ASSERT_GE(builders().size(), 4u);
  EXPECT_EQ(builders()[0].name, "homework");
  for (const BuilderInfo& b : builders()) EXPECT_EQ(find_builder(b.name), &b);
  EXPECT_EQ(find_builder("no such builder"), nullptr);
}

// By hand: unit spheres at the corners of [0,4]x[0,12]x[0,8], numbered out of order. The homework
// cuts x, then y, then z, so leaf k is the corner whose (x, y, z) are the bits of k; longest_axis
// cuts the root's longest extent, y (6 x 14 x 10), then z (6 x 2 x 10), then x, so leaf k is the
// corner whose (y, z, x) are its bits.
TEST(Builders, BoxCornersInHandComputedOrder) {
  constexpr int kCornerOf[8] = {5, 2, 7, 0, 3, 6, 1, 4};  // sphere i sits at corner kCornerOf[i]
  std::vector<Aabb> boxes;
  for (const int c : kCornerOf) {
    const Vec3 centre{c & 4 ? 4.0f : 0.0f, c & 2 ? 12.0f : 0.0f, c & 1 ? 8.0f : 0.0f};
    boxes.push_back({centre - Vec3{1, 1, 1}, centre + Vec3{1, 1, 1}});
  }
  const auto sphere_at = [&](int corner) {
    return uint32_t(std::find(std::begin(kCornerOf), std::end(kCornerOf), corner) -
                    std::begin(kCornerOf));
  };
  const CompleteTree homework = build_tree(*find_builder("homework"), boxes);
  const CompleteTree longest = build_tree(*find_builder("longest_axis"), boxes);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(homework.nodes[k].prim(), sphere_at(k)) << "leaf " << k;
    const int x = k & 1, y = k >> 2 & 1, z = k >> 1 & 1;
    EXPECT_EQ(longest.nodes[k].prim(), sphere_at(x * 4 + y * 2 + z)) << "leaf " << k;
  }
  // Interior nodes 3 (the root), 1 and 5 (depth 1), 0, 2, 4, 6 (depth 2).
  const int depth_of[7] = {2, 1, 2, 0, 2, 1, 2};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(homework.nodes[i].split_axis(), depth_of[i]) << "node " << i;
    EXPECT_EQ(longest.nodes[i].split_axis(), (depth_of[i] + 1) % 3) << "node " << i;
  }
  EXPECT_TRUE(same_box(homework.nodes[3].box, {{-1, -1, -1}, {5, 13, 9}}));
  EXPECT_TRUE(same_box(homework.nodes[1].box, {{-1, -1, -1}, {1, 13, 9}}));
}

TEST(Builders, UniformScenesGiveTheHomeworkTree) {
  for (const uint32_t n : kSizes) {
    const std::vector<Aabb> boxes = test::sphere_boxes(make_uniform_scene(n).spheres);
    for (const BuilderInfo& b : builders()) {
      check_tree(b, boxes, {}, "n=" + std::to_string(n));
      check_tree(b, boxes, {1}, "cutoff 1, n=" + std::to_string(n));
    }
  }
}

TEST(Builders, AllPartitionMethodsBuildTheSameBytes) {
  for (const uint32_t n : kSizes) {
    expect_builders_agree(test::sphere_boxes(make_uniform_scene(n).spheres),
                          "n=" + std::to_string(n));
  }
}

// Identical boxes: every key ties, so the primitive index alone must order the leaves.
TEST(Builders, AllEqualBoxesKeepPrimitiveOrder) {
  for (const uint32_t n : kSizes) {
    const std::vector<Aabb> boxes(n, Aabb{{0.25f, 0.5f, 0.75f}, {1.0f, 1.0f, 1.0f}});
    for (const BuilderInfo& b : builders()) {
      check_tree(b, boxes, {}, "equal boxes, n=" + std::to_string(n));
      const CompleteTree tree = build_tree(b, boxes);
      for (uint32_t i = 0; i < n; ++i) ASSERT_EQ(tree.nodes[i].prim(), i) << b.name;
    }
    expect_builders_agree(boxes, "equal boxes, n=" + std::to_string(n));
  }
}

// Lower corners from a handful of values, some negative: many ties, and ordered_bits' sign flip.
TEST(Builders, DuplicateAndNegativeKeysBuildCorrectly) {
  for (const uint32_t n : kSizes) {
    SplitMix64 rng(n);
    std::vector<Aabb> boxes(n);
    for (Aabb& box : boxes) {
      for (int a = 0; a < 3; ++a) {
        box.lo[a] = float(int(rng.next() % 5) - 2) * 0.5f;
        box.hi[a] = box.lo[a] + float(rng.next() % 3) * 0.25f;
      }
    }
    for (const BuilderInfo& b : builders()) {
      check_tree(b, boxes, {}, "duplicate keys, n=" + std::to_string(n));
      check_tree(b, boxes, {3}, "duplicate keys, cutoff 3, n=" + std::to_string(n));
    }
    expect_builders_agree(boxes, "duplicate keys, n=" + std::to_string(n));
  }
}

// The key ends in the primitive index, so the tree cannot depend on the order slots come in.
TEST(Builders, InputOrderDoesNotMatter) {
  for (const uint32_t n : {9u, 1000u, 1025u}) {
    const std::vector<Aabb> boxes = test::sphere_boxes(make_uniform_scene(n).spheres);
    std::vector<uint32_t> order(n);
    for (uint32_t i = 0; i < n; ++i) order[i] = i;
    SplitMix64 rng(n);
    for (uint32_t i = n - 1; i > 0; --i) std::swap(order[i], order[rng.next() % (i + 1)]);
    for (const BuilderInfo& b : builders()) {
      CompleteTree shuffled{Buffer<Node>(n)};
      for (uint32_t i = 0; i < n; ++i) shuffled.nodes[i] = {boxes[order[i]], order[i]};
      b.build(shuffled.nodes, {});
      EXPECT_TRUE(same_nodes(shuffled, build_tree(b, boxes))) << b.name << " n=" << n;
    }
  }
}

TEST(Builders, EmptyInputIsAnEmptyTree) {
  for (const BuilderInfo& b : builders()) {
    EXPECT_EQ(build_tree(b, std::span<const Aabb>{}).leaf_count(), 0u) << b.name;
  }
}

}  // namespace
}  // namespace bvhlab
