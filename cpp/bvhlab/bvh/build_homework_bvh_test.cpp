#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/bvh/homework_bvh.h"
#include "bvhlab/bvh/wide/wide_bvh.h"
#include "bvhlab/scene/scene_family.h"
#include "bvhlab/testing/bvh_testing.h"
#include "bvhlab/testing/testing.h"
#include "bvhlab/trace/frame_diff.h"
#include "bvhlab/trace/trace.h"

namespace bvhlab {
namespace {

const BvhBuilderInfo& homework_bvh() {
  return *find_bvh_builder("homework_bvh");
}

bool same_bits(const Aabb& a, const Aabb& b) {
  return std::memcmp(&a, &b, sizeof(Aabb)) == 0;
}

/* The same hit bit for bit: sphere, t and leaf (the leaves are numbered alike in both trees). */
bool same_hit(const Hit& a, const Hit& b) {
  return a.prim == b.prim && a.leaf == b.leaf && std::memcmp(&a.t, &b.t, sizeof(float)) == 0;
}

class HomeworkBvh : public testing::TestWithParam<uint32_t> {};

INSTANTIATE_TEST_SUITE_P(SceneSizes, HomeworkBvh,
                         testing::Values(1, 2, 3, 7, 8, 9, 1000, 1023, 1025, 4097));

// Walks the implicit tree and the Bvh together: each interior node has its implicit node's box
// and each leaf i holds leaf i's primitive with that primitive's box, bit for bit.
TEST_P(HomeworkBvh, NodeByNodeTheHomeworkBuildersTree) {
  const uint32_t n = GetParam();
  const std::vector<Aabb> boxes = test::sphere_boxes(make_uniform_scene(n).spheres);
  const CompleteTree tree = build_tree(*find_builder("homework"), boxes);
  const Bvh bvh = homework_bvh().build(boxes, {});
  test::expect_valid(bvh, boxes, {1, 16}, "homework_bvh");
  ASSERT_EQ(bvh.nodes.size(), 2 * std::size_t{n} - 1);
  struct Visit {
    uint32_t node, first, n;
  };
  std::vector<Visit> stack{{0, 0, n}};
  std::size_t visited = 0;
  while (!stack.empty()) {
    const auto [at, first, count] = stack.back();
    stack.pop_back();
    ++visited;
    const BvhNode& node = bvh.nodes[at];
    if (count == 1) {
      ASSERT_TRUE(node.is_leaf() && node.count == 1 && node.first == first) << "node " << at;
      ASSERT_EQ(bvh.prim_ids[first], tree.nodes[first].prim()) << "leaf " << first;
      ASSERT_TRUE(same_bits(node.box, boxes[bvh.prim_ids[first]])) << "leaf " << first;
      continue;
    }
    ASSERT_FALSE(node.is_leaf()) << "node " << at;
    ASSERT_TRUE(same_bits(node.box, tree.nodes[root_of(first, count)].box)) << "node " << at;
    const uint32_t left = left_size(count);
    stack.push_back({node.first, first, left});
    stack.push_back({node.first + 1, first + left, count - left});
  }
  EXPECT_EQ(visited, bvh.nodes.size());
}

// The homework's tree whatever the configuration: its leaves are its own.
TEST_P(HomeworkBvh, IgnoresTheConfiguration) {
  const std::vector<Aabb> boxes = test::sphere_boxes(make_uniform_scene(GetParam()).spheres);
  const Bvh want = homework_bvh().build(boxes, {});
  for (const BvhConfig& config : test::test_configs()) {
    const Bvh got = homework_bvh().build(boxes, config);
    ASSERT_EQ(got.prim_ids, want.prim_ids);
    ASSERT_EQ(got.nodes.size(), want.nodes.size());
    for (std::size_t i = 0; i < got.nodes.size(); ++i)
      ASSERT_TRUE(same_bits(got.nodes[i].box, want.nodes[i].box) &&
                  got.nodes[i].first == want.nodes[i].first &&
                  got.nodes[i].count == want.nodes[i].count)
          << "node " << i;
  }
}

TEST(HomeworkBvh, RegisteredApartFromTheHomeworkBuilder) {
  EXPECT_EQ(homework_bvh().fixed_leaf_size, 1u);
  EXPECT_EQ(find_bvh_builder("homework"), nullptr) << "a result name would not tell them apart";
  EXPECT_TRUE(homework_bvh().build({}, {}).nodes.empty());
}

/* One scene's homework tree, implicit and as homework_bvh's Bvh (binary, and collapsed to
   8-wide), each as its traversals read it. */
struct Trees {
  test::TestScene homework;  // trees[0]: the homework builder's
  Bvh bvh;
  WideBvh wide;
  std::vector<Sphere> leaf_spheres;

  explicit Trees(std::span<const Sphere> spheres)
      : homework(spheres),
        bvh(homework_bvh().build(homework.boxes, {})),
        wide(collapse_to_wide(bvh)),
        leaf_spheres(bvh_leaf_spheres(bvh.prim_ids, spheres)) {}

  TreeView view(TreeKind kind) const {
    if (kind == TreeKind::homework) return homework.view(0);
    if (kind == TreeKind::bvh) return BvhView{bvh.nodes, bvh.prim_ids, leaf_spheres};
    return WideView{wide.nodes, wide.prim_ids, leaf_spheres};
  }
};

/* Every explicit-BVH traversal this CPU runs: binary, packets and 8-wide. */
std::vector<const Traversal*> bvh_lines() {
  std::vector<const Traversal*> out;
  for (const TreeKind kind : {TreeKind::bvh, TreeKind::wide_bvh})
    for (const Traversal* t : test::lines_of(kind))
      if (t->supported()) out.push_back(t);
  return out;
}

/* Counts the answers that are not `want`'s bit for bit, and checks them as frame_diff does. */
void expect_identical(const std::vector<Hit>& want, const std::vector<Hit>& got, int width,
                      const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  const int height = int(want.size()) / width;
  const FrameDiff diff = diff_frames(Frame{width, height, want}, Frame{width, height, got});
  EXPECT_TRUE(diff.same()) << what << ": " << diff.summary();
  int differing = 0;
  for (std::size_t i = 0; i < want.size(); ++i) differing += !same_hit(want[i], got[i]);
  EXPECT_EQ(differing, 0) << what << ": answers whose sphere, t or leaf differ";
}

/* Not a multiple of the 4x4 tiles either way, so partial packets are traced too. */
Camera odd_camera() {
  Camera camera;
  camera.width = 130;
  camera.height = 97;
  return camera;
}

void expect_identical_images(std::span<const Sphere> spheres, const std::string& scene) {
  const Camera camera = odd_camera();
  const Trees trees(spheres);
  const std::vector<Hit> want =
      trace_frame(trees.view(TreeKind::homework), camera, test::recursive()).hits;
  EXPECT_GT(hit_pixels(want), 0u) << scene;
  ASSERT_GE(bvh_lines().size(), 3u) << "binary, packet16_scalar and wide8_scalar run anywhere";
  for (const Traversal* t : bvh_lines())
    expect_identical(want, trace_frame(trees.view(t->tree), camera, *t).hits, camera.width,
                     scene + " " + std::string(t->name));
}

// Every explicit-BVH traversal of the homework's tree draws the homework's recursive image bit
// for bit: culling by a box never changes the nearest hit, ties go to the lower sphere index
// whatever the visiting order, and the leaves are numbered alike.
class HomeworkBvhImage : public testing::TestWithParam<uint32_t> {};

INSTANTIATE_TEST_SUITE_P(SceneSizes, HomeworkBvhImage, testing::Values(1, 7, 1000, 4097));

TEST_P(HomeworkBvhImage, EveryTraversalDrawsTheRecursiveImage) {
  expect_identical_images(make_uniform_scene(GetParam()).spheres,
                          "uniform n=" + std::to_string(GetParam()));
}

TEST(HomeworkBvhImage, EveryTraversalDrawsTheRecursiveImageOfEveryFamily) {
  for (const SceneFamily& family : scene_families())
    expect_identical_images(make_scene(family, 1025).spheres, std::string(family.name));
}

// The same for rays that stress culling: along box faces, at box corners and edges, grazing.
TEST_P(HomeworkBvhImage, EveryTraversalGivesTheRecursiveAnswersToHardRays) {
  const Trees trees(make_uniform_scene(GetParam()).spheres);
  const std::vector<Ray> rays = test::hard_rays(trees.homework.spheres, GetParam());
  const std::vector<Hit> want =
      test::trace_all(test::recursive(), trees.view(TreeKind::homework), rays);
  for (const Traversal* t : bvh_lines())
    expect_identical(want, test::trace_all(*t, trees.view(t->tree), rays), 1, std::string(t->name));
}

}  // namespace
}  // namespace bvhlab
