#include "bvhlab/homework/quality.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "bvhlab/geom/rng.h"
#include "bvhlab/homework/build.h"
#include "bvhlab/homework/traverse.h"
#include "bvhlab/scene/scene.h"
#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

using test::quality_of;

void expect_same(const TreeQuality& a, const TreeQuality& b, double tolerance) {
  EXPECT_NEAR(a.sah_cost, b.sah_cost, tolerance * b.sah_cost);
  EXPECT_NEAR(a.area_weighted_aspect, b.area_weighted_aspect, tolerance * b.area_weighted_aspect);
  EXPECT_NEAR(a.thin_fraction, b.thin_fraction, tolerance * b.thin_fraction);
  EXPECT_NEAR(a.right_spine_aspect, b.right_spine_aspect, tolerance * b.right_spine_aspect);
  EXPECT_EQ(a.right_spine_length, b.right_spine_length);
}

TEST(TreeQuality, NoSphereAndOneSphere) {
  EXPECT_EQ(tree_quality({}, {}).sah_cost, 0.0);
  const std::vector<Sphere> one{{{0.5f, 0.5f, 0.5f}, 0.25f}};
  const TreeQuality q = quality_of(one);
  EXPECT_EQ(q.sah_cost, 1.0);  // a ray through the root tests the one sphere
  EXPECT_EQ(q.thin_fraction, 0.0);
  EXPECT_EQ(q.right_spine_length, 0u);
}

// Unit spheres at x = 0 and 4: leaves 2x2x2 (half area 12), the root 6x2x2 (half area 28,
// aspect 3, not thin).
TEST(TreeQuality, TwoSpheresByHand) {
  const std::vector<Sphere> spheres{{{0, 0, 0}, 1}, {{4, 0, 0}, 1}};
  const TreeQuality q = quality_of(spheres);
  EXPECT_DOUBLE_EQ(q.sah_cost, (28.0 + 12 + 12) / 28);
  EXPECT_DOUBLE_EQ(q.area_weighted_aspect, 3.0);
  EXPECT_EQ(q.thin_fraction, 0.0);
  EXPECT_DOUBLE_EQ(q.right_spine_aspect, 3.0);
  EXPECT_EQ(q.right_spine_length, 1u);
}

// Unit spheres at (0,0,0), (2,0,0) and (2,8,0): the root puts the first two on its left (a 4x2x2
// box: half area 20, aspect 2) and the third alone on its right; the root is 4x10x2 (half area
// 68, aspect 5: thin). Moving the third to y = 6 makes the root 4x8x2 (half area 56), of aspect
// exactly 4, which is not "over 4".
TEST(TreeQuality, ThreeSpheresByHand) {
  std::vector<Sphere> spheres{{{0, 0, 0}, 1}, {{2, 0, 0}, 1}, {{2, 8, 0}, 1}};
  TreeQuality q = quality_of(spheres);
  EXPECT_DOUBLE_EQ(q.sah_cost, (68.0 + 20 + 3 * 12) / 68);
  EXPECT_DOUBLE_EQ(q.area_weighted_aspect, (68.0 * 5 + 20 * 2) / (68 + 20));
  EXPECT_DOUBLE_EQ(q.thin_fraction, 0.5);
  EXPECT_DOUBLE_EQ(q.right_spine_aspect, 5.0);
  EXPECT_EQ(q.right_spine_length, 1u);

  spheres[2].center.y = 6;
  q = quality_of(spheres);
  EXPECT_DOUBLE_EQ(q.sah_cost, (56.0 + 20 + 3 * 12) / 56);
  EXPECT_DOUBLE_EQ(q.area_weighted_aspect, (56.0 * 4 + 20 * 2) / (56 + 20));
  EXPECT_EQ(q.thin_fraction, 0.0);
}

// Six touching unit spheres along x. The root (12x2x2: half area 52, aspect 6) holds four on its
// left (8x2x2: 36, aspect 4) as two pairs (4x2x2: 20, aspect 2) and one pair on its right (20,
// aspect 2); the right spine is the root and that pair.
TEST(TreeQuality, SixSpheresInARowByHand) {
  std::vector<Sphere> spheres;
  for (int i = 0; i < 6; ++i) spheres.push_back({{2.0f * float(i), 0, 0}, 1});
  const TreeQuality q = quality_of(spheres);
  EXPECT_DOUBLE_EQ(q.sah_cost, (52.0 + 36 + 3 * 20 + 6 * 12) / 52);
  EXPECT_DOUBLE_EQ(q.area_weighted_aspect, (52.0 * 6 + 36 * 4 + 3 * 20 * 2) / (52 + 36 + 3 * 20));
  EXPECT_DOUBLE_EQ(q.thin_fraction, 1.0 / 5);
  EXPECT_DOUBLE_EQ(q.right_spine_aspect, (52.0 * 6 + 20 * 2) / (52 + 20));
  EXPECT_EQ(q.right_spine_length, 2u);
}

// Sizes and shapes only: moving the scene changes nothing, and neither does scaling it, which
// multiplies every area by the same factor and leaves every ratio of extents alone.
TEST(TreeQuality, InvariantUnderTranslationAndScale) {
  const Scene scene = make_uniform_scene(3000);
  const std::vector<Sphere> spheres(scene.spheres.begin(), scene.spheres.end());
  const TreeQuality q = quality_of(spheres);
  const auto transformed = [&](float scale, Vec3 offset) {
    std::vector<Sphere> out;
    for (const Sphere& s : spheres) out.push_back({scale * s.center + offset, scale * s.radius});
    return out;
  };
  // Scaling by a power of two is exact in float: the metrics are the same bit for bit.
  const TreeQuality exact = quality_of(transformed(8.0f, {}));
  EXPECT_EQ(exact.sah_cost, q.sah_cost);
  EXPECT_EQ(exact.area_weighted_aspect, q.area_weighted_aspect);
  EXPECT_EQ(exact.thin_fraction, q.thin_fraction);
  EXPECT_EQ(exact.right_spine_aspect, q.right_spine_aspect);
  for (const Vec3 offset : {Vec3{0.3f, -1.7f, 2.1f}, Vec3{-4, 2, 0}}) {
    SCOPED_TRACE("moved by (" + std::to_string(offset.x) + ", " + std::to_string(offset.y) + ", " +
                 std::to_string(offset.z) + "): only rounding may change");
    expect_same(quality_of(transformed(1.0f, offset)), q, 1e-4);
  }
  expect_same(quality_of(transformed(3.0f, {})), q, 1e-4);
}

// The tree depends on the spheres, not on the order they come in: in this scene no two spheres
// share a coordinate, so the index never has to break a tie.
TEST(TreeQuality, InvariantUnderPermutation) {
  const Scene scene = make_uniform_scene(1000);
  std::vector<Sphere> spheres(scene.spheres.begin(), scene.spheres.end());
  const TreeQuality q = quality_of(spheres);
  SplitMix64 rng(3);
  for (std::size_t i = spheres.size() - 1; i > 0; --i)
    std::swap(spheres[i], spheres[rng.next() % (i + 1)]);
  expect_same(quality_of(spheres), q, 0);
}

}  // namespace
}  // namespace bvhlab
