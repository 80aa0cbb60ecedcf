#include "bvhlab/pkd/build.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "bvhlab/pkd/subtree_slots.h"
#include "bvhlab/scene/scene.h"
#include "bvhlab/scene/scene_family.h"

namespace bvhlab {
namespace {

/* Every node of heap node i's subtree. */
std::vector<uint64_t> subtree_of(uint64_t i, uint64_t n) {
  std::vector<uint64_t> out;
  for (std::vector<uint64_t> todo{i}; !todo.empty();) {
    const uint64_t k = todo.back();
    todo.pop_back();
    if (k >= n) continue;
    out.push_back(k);
    todo.push_back(2 * k + 1);
    todo.push_back(2 * k + 2);
  }
  return out;
}

/* The tree holds each sphere once, at its own centre, and every node splits its subtree at its
   centre on its axis. */
void expect_pkd_tree(const PkdTree& tree, std::span<const Sphere> spheres,
                     const std::string& what) {
  const PkdView v = tree.view();
  ASSERT_EQ(v.nodes.size(), spheres.size()) << what;
  std::set<uint32_t> ids;
  for (std::size_t i = 0; i < v.nodes.size(); ++i) {
    const PkdNode& p = v.nodes[i];
    ids.insert(p.id());
    ASSERT_LT(p.id(), spheres.size()) << what;
    EXPECT_EQ(p.center.x, spheres[p.id()].center.x) << what;
    EXPECT_EQ(p.center.y, spheres[p.id()].center.y) << what;
    EXPECT_EQ(p.center.z, spheres[p.id()].center.z) << what;
    EXPECT_EQ(v.radius_of(i), spheres[p.id()].radius) << what;
    const int a = v.axis(i);
    for (const uint64_t k : subtree_of(2 * i + 1, v.nodes.size()))
      ASSERT_LE(v.nodes[k].center[a], p.center[a]) << what << ": node " << i << ", left " << k;
    for (const uint64_t k : subtree_of(2 * i + 2, v.nodes.size()))
      ASSERT_GE(v.nodes[k].center[a], p.center[a]) << what << ": node " << i << ", right " << k;
  }
  EXPECT_EQ(ids.size(), spheres.size()) << what;
}

TEST(PkdTree, SubtreeSizesAddUpLevelByLevel) {
  for (const uint64_t n : {1, 2, 3, 4, 5, 6, 7, 8, 9, 100, 1023, 1024, 1025}) {
    EXPECT_EQ(pkd_subtree_size(0, n), n);
    for (uint64_t i = 0; i < n; ++i)
      EXPECT_EQ(pkd_subtree_size(i, n),
                1 + pkd_subtree_size(2 * i + 1, n) + pkd_subtree_size(2 * i + 2, n))
          << "n " << n << " node " << i;
    EXPECT_EQ(pkd_subtree_size(n, n), 0u);
  }
}

TEST(PkdTree, SubtreeSlotsAreTheSubtreeLeftThenRootThenRight) {
  for (const uint64_t n : {2, 3, 6, 10, 37, 64, 1000}) {
    std::vector<PkdNode> nodes(n);
    for (uint64_t root = 0; 2 * root + 1 < n; ++root) {
      const SubtreeSlots slots(nodes, root);
      std::vector<uint64_t> got;
      for (std::size_t k = 0; k < slots.size(); ++k) got.push_back(slots.heap_index(k));
      ASSERT_EQ(got[slots.left_size()], root);
      std::vector<uint64_t> left(got.begin(), got.begin() + std::ptrdiff_t(slots.left_size()));
      std::vector<uint64_t> right(got.begin() + std::ptrdiff_t(slots.left_size()) + 1, got.end());
      auto want_left = subtree_of(2 * root + 1, n), want_right = subtree_of(2 * root + 2, n);
      std::sort(left.begin(), left.end());
      std::sort(right.begin(), right.end());
      std::sort(want_left.begin(), want_left.end());
      std::sort(want_right.begin(), want_right.end());
      EXPECT_EQ(left, want_left) << "n " << n << " root " << root;
      EXPECT_EQ(right, want_right) << "n " << n << " root " << root;
      EXPECT_EQ(&slots[slots.left_size()], &nodes[root]);
    }
  }
}

TEST(PkdTree, SubtreeSlotsIterateAsARandomAccessRange) {
  const Scene scene = make_uniform_scene(1000);
  std::vector<PkdNode> nodes;
  for (uint32_t i = 0; i < 1000; ++i) nodes.push_back({scene.spheres[i].center, i});
  const SubtreeSlots slots(nodes, 2);
  const auto by_x = [](const PkdNode& a, const PkdNode& b) { return a.center.x < b.center.x; };
  std::sort(slots.begin(), slots.begin() + std::ptrdiff_t(slots.size()), by_x);
  for (std::size_t k = 1; k < slots.size(); ++k)
    ASSERT_LE(slots[k - 1].center.x, slots[k].center.x);
  std::set<uint32_t> ids;
  for (const uint64_t i : subtree_of(2, nodes.size())) ids.insert(nodes[i].id());
  EXPECT_EQ(ids.size(), slots.size());  // a permutation within the subtree, nothing lost
}

TEST(PkdBuild, EverySizeAndSplitGivesAPkdTree) {
  for (const PkdSplit split : {PkdSplit::cycling, PkdSplit::longest})
    for (const uint32_t n : {1u, 2u, 3u, 4u, 5u, 7u, 8u, 9u, 31u, 100u, 1000u, 4097u}) {
      const Scene scene = make_uniform_scene(n);
      expect_pkd_tree(
          make_pkd_tree(scene.spheres, {split}), scene.spheres,
          "n " + std::to_string(n) + (split == PkdSplit::cycling ? " cycling" : " longest"));
    }
}

TEST(PkdBuild, EveryFamilyKeepsItsRadii) {
  for (const SceneFamily& family : scene_families()) {
    const Scene scene = make_scene(family, 2000);
    const PkdTree tree = make_pkd_tree(scene.spheres);
    expect_pkd_tree(tree, scene.spheres, std::string(family.name));
    float largest = 0;
    for (const Sphere& s : scene.spheres) largest = std::max(largest, s.radius);
    EXPECT_EQ(tree.radius, largest) << family.name;
  }
}

TEST(PkdBuild, SubtreeBoundsAreEachSubtreesLargestRadius) {
  // Deeper than 2^17 nodes, so that nodes several levels below the bounded ones fold into them.
  const Scene scene = make_scene(*find_scene_family("mixed_radii"), 300000);
  const PkdTree tree = make_pkd_tree(scene.spheres, {PkdSplit::cycling, kDefaultCutoff, 2});
  ASSERT_EQ(tree.subtree_radius.size(), kPkdBoundNodes);             // the deeper ones inherit
  std::vector<float> largest(tree.radii.begin(), tree.radii.end());  // bottom up, every node
  for (std::size_t i = largest.size(); i-- > 1;)
    largest[(i - 1) / 2] = std::max(largest[(i - 1) / 2], largest[i]);
  for (uint64_t i = 0; i < kPkdBoundNodes; ++i)
    ASSERT_EQ(tree.subtree_radius[i], largest[i]) << "node " << i;
  EXPECT_TRUE(make_pkd_tree(make_uniform_scene(100).spheres).subtree_radius.empty());
}

TEST(PkdBuild, EqualCoordinatesStillSplit) {
  std::vector<Sphere> spheres;
  for (int i = 0; i < 300; ++i) spheres.push_back({{0.5f, float(i % 3), float(i % 7)}, 0.01f});
  for (const PkdSplit split : {PkdSplit::cycling, PkdSplit::longest})
    expect_pkd_tree(make_pkd_tree(spheres, {split}), spheres, "equal x");
}

TEST(PkdBuild, TheLongestSplitStoresTheLongestExtent) {
  std::vector<Sphere> spheres;
  for (int i = 0; i < 64; ++i)
    spheres.push_back({{0.01f * float(i % 4), float(i), 0.1f * float(i % 8)}, 0.01f});
  const PkdTree tree = make_pkd_tree(spheres, {PkdSplit::longest});
  EXPECT_EQ(tree.view().axis(0), 1);  // y spreads over 63, x over 0.03, z over 0.7
  expect_pkd_tree(tree, spheres, "longest");
}

TEST(PkdBuild, TheSameTreeOnAnyThreadCountAndBreakpoint) {
  const Scene scene = make_uniform_scene(20000);
  for (const PkdSplit split : {PkdSplit::cycling, PkdSplit::longest}) {
    const PkdTree one = make_pkd_tree(scene.spheres, {split, kDefaultCutoff, 1});
    for (const int threads : {2, 3, 4}) {
      const PkdTree many = make_pkd_tree(scene.spheres, {split, kDefaultCutoff, threads});
      ASSERT_EQ(many.nodes.size(), one.nodes.size());
      for (std::size_t i = 0; i < one.nodes.size(); ++i)
        ASSERT_EQ(many.nodes[i].word, one.nodes[i].word) << threads << " threads, node " << i;
    }
    // Distinct keys fix the tree: the breakpoint only changes how it is found.
    const PkdTree by_insertion = make_pkd_tree(scene.spheres, {split, 1, 2});
    for (std::size_t i = 0; i < one.nodes.size(); ++i)
      ASSERT_EQ(by_insertion.nodes[i].word, one.nodes[i].word) << "cutoff 1, node " << i;
  }
}

TEST(PkdBuild, ItsWorkIsEverySplitsSubtree) {
  for (const uint64_t n : {0, 1, 2, 3, 4, 7, 8, 100, 1023, 1024, 4097}) {
    uint64_t work = 0;
    for (uint64_t i = 0; 2 * i + 1 < n; ++i) work += pkd_subtree_size(i, n);
    EXPECT_EQ(pkd_build_work(n), work) << "n " << n;
  }
}

TEST(PkdBuild, ProgressIsToldInStepsToTheEnd) {
  for (const int threads : {1, 2}) {
    std::mutex m;
    std::map<std::string, std::vector<int>> told;
    const PkdProgress progress = [&](std::string_view stage, int percent) {
      const std::lock_guard lock(m);
      told[std::string(stage)].push_back(percent);
    };
    const uint64_t n = 300'000;  // subtrees above the reporting grain and below it
    const PkdTree tree = make_pkd_tree(
        n,
        [](uint64_t i) {
          return Sphere{{float(i % 1000), float(i % 977), float(i)}, 0.1f};
        },
        {PkdSplit::cycling, kDefaultCutoff, threads}, progress);
    ASSERT_EQ(tree.nodes.size(), n);
    const std::vector<int> steps{10, 20, 30, 40, 50, 60, 70, 80, 90, 100};
    for (const std::string stage : {"making the spheres", "building"}) {
      EXPECT_EQ(told[stage], steps) << stage << ", " << threads << " threads";
    }
    EXPECT_EQ(told.size(), 2u);
  }
}

TEST(PkdBuild, TheFamiliesSpheresMadeOneByOneGiveTheArraysTree) {
  for (const SceneFamily& family : scene_families()) {
    const Scene scene = make_scene(family, 5000);
    const SceneParams params = family.params(5000, kDefaultSeed);
    const PkdTree from_array = make_pkd_tree(scene.spheres, {PkdSplit::cycling, 8, 2});
    const PkdTree made = make_pkd_tree(5000, [&](uint64_t i) { return family.sphere(params, i); },
                                       {PkdSplit::cycling, 8, 2});
    ASSERT_EQ(made.nodes.size(), from_array.nodes.size());
    for (std::size_t i = 0; i < made.nodes.size(); ++i)
      ASSERT_EQ(made.nodes[i].word, from_array.nodes[i].word) << family.name << " node " << i;
    EXPECT_EQ(made.radius, from_array.radius);
    EXPECT_EQ(made.radii.size(), from_array.radii.size());
    EXPECT_TRUE(std::equal(made.subtree_radius.begin(), made.subtree_radius.end(),
                           from_array.subtree_radius.begin(), from_array.subtree_radius.end()));
    expect_pkd_tree(made, scene.spheres, std::string(family.name) + " made");
  }
}

TEST(PkdBuild, TheRegistryNamesBothSplits) {
  ASSERT_NE(find_pkd_builder("pkd"), nullptr);
  EXPECT_EQ(find_pkd_builder("pkd")->split, PkdSplit::cycling);
  EXPECT_EQ(pkd_builders().front().name, "pkd");
  ASSERT_NE(find_pkd_builder("pkd_longest"), nullptr);
  EXPECT_EQ(find_pkd_builder("pkd_longest")->split, PkdSplit::longest);
  EXPECT_EQ(find_pkd_builder("homework"), nullptr);
}

}  // namespace
}  // namespace bvhlab
