// The homework's claim that "if the number of objects is far from a power of two, there will be
// many long, thin boxes on the right side of the tree", against what the tree's shape alone
// implies. At N = 2^k + m the root keeps the 2^k spheres of least x on its left and puts the
// other m on its right: a slab about m / N of the scene thick and as wide and high as the scene,
// which the boxes below it cut across, so for 1 << m << 2^k they are long and thin. At N = 2^k
// every box is halved along x, y and z in turn and none is thin.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "bvhlab/homework/build.h"
#include "bvhlab/homework/quality.h"
#include "bvhlab/homework/traverse.h"
#include "bvhlab/scene/scene.h"
#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

using test::quality_of;

constexpr float kRadius = 0.25f;

/* Spheres at the integer points of [0, nx) x [0, ny) x [0, nz), numbered x-major (index
   (i * ny + j) * nz + l), so that split keys that tie, which the index orders, go by y then z. */
std::vector<Sphere> lattice(int nx, int ny, int nz) {
  std::vector<Sphere> spheres;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int l = 0; l < nz; ++l) spheres.push_back({{float(i), float(j), float(l)}, kRadius});
  return spheres;
}

/* A box of the lattice tree by how many spheres it spans along each axis. */
struct Counts {
  int x, y, z;
};
double extent(int count) {
  return count - 1 + 2.0 * kRadius;
}
double half_area(Counts c) {
  const double x = extent(c.x), y = extent(c.y), z = extent(c.z);
  return x * y + y * z + z * x;
}
double aspect(Counts c) {
  const double x = extent(c.x), y = extent(c.y), z = extent(c.z);
  return std::max({x, y, z}) / std::min({x, y, z});
}

/* `nodes` interior boxes of the same shape. */
struct Level {
  double nodes;
  Counts counts;
};

/* The definitions of quality.h applied to a tree given level by level. */
TreeQuality expected(std::span<const Level> interior, uint32_t leaves,
                     std::span<const Counts> spine) {
  double area = 0, weighted = 0, count = 0, thin = 0;
  for (const Level& l : interior) {
    area += l.nodes * half_area(l.counts);
    weighted += l.nodes * half_area(l.counts) * aspect(l.counts);
    count += l.nodes;
    thin += aspect(l.counts) > 4 ? l.nodes : 0;
  }
  TreeQuality q;
  q.sah_cost = (area + leaves * half_area({1, 1, 1})) / half_area(interior[0].counts);
  q.area_weighted_aspect = weighted / area;
  q.thin_fraction = thin / count;
  double spine_area = 0, spine_weighted = 0;
  for (const Counts c : spine) {
    spine_area += half_area(c);
    spine_weighted += half_area(c) * aspect(c);
  }
  q.right_spine_aspect = spine_weighted / spine_area;
  q.right_spine_length = uint32_t(spine.size());
  return q;
}

/* A cube of 2^a spheres a side: each split halves one axis exactly (the lower half of the
   lattice planes goes left), x, y, z in turn from `first_axis`; 2^d boxes at depth d. */
std::vector<Level> cube_levels(int a, int first_axis) {
  std::vector<Level> levels;
  int c[3] = {1 << a, 1 << a, 1 << a};
  for (int d = 0; d < 3 * a; ++d) {
    levels.push_back({std::ldexp(1.0, d), {c[0], c[1], c[2]}});
    c[(first_axis + d) % 3] /= 2;
  }
  return levels;
}

void expect_quality(const TreeQuality& got, const TreeQuality& want) {
  EXPECT_NEAR(got.sah_cost, want.sah_cost, 1e-9 * want.sah_cost);
  EXPECT_NEAR(got.area_weighted_aspect, want.area_weighted_aspect, 1e-9);
  EXPECT_NEAR(got.thin_fraction, want.thin_fraction, 1e-12);
  EXPECT_NEAR(got.right_spine_aspect, want.right_spine_aspect, 1e-9);
  EXPECT_EQ(got.right_spine_length, want.right_spine_length);
}

// 16^3 = 2^12 spheres: the boxes are cubes and halves and quarters of cubes, of aspect at most 3
// (a box one sphere by two by two: 1.5 / 0.5); the right spine is one box a depth, 12 of them.
TEST(ThinBoxes, PowerOfTwoLatticeHasNone) {
  const std::vector<Level> levels = cube_levels(4, 0);
  std::vector<Counts> spine;
  for (const Level& l : levels) spine.push_back(l.counts);
  const TreeQuality q = quality_of(lattice(16, 16, 16));
  expect_quality(q, expected(levels, 4096, spine));
  EXPECT_EQ(q.thin_fraction, 0.0);
  EXPECT_EQ(q.right_spine_length, 12u);
}

// One layer more, 2^12 + 2^8 spheres: the root (17 x 16 x 16) keeps the 16^3 cube on its left,
// whose splits start at y (the same shapes, axes turned), and puts the layer x = 16 on its right:
// a slab 1 x 16 x 16 of aspect 15.5 / 0.5 = 31. Below it the splits go y, z, then x, which the
// tie on x turns into a split by index, that is by y: 1x8x16, 1x8x8, 1x4x8, 1x2x8, 1x2x4 (aspect
// 7), 1x1x4 (7), 1x1x2 (3). The slab and its first six levels are thin, 2^7 - 1 = 127 boxes of
// the 4351; the right spine runs down the slab, one box a level, 9 in all.
TEST(ThinBoxes, OneLayerMoreGivesThinBoxesOnTheRight) {
  const std::vector<Counts> slab{{1, 16, 16}, {1, 8, 16}, {1, 8, 8}, {1, 4, 8},
                                 {1, 2, 8},   {1, 2, 4},  {1, 1, 4}, {1, 1, 2}};
  std::vector<Level> levels{{1, {17, 16, 16}}};
  for (const Level& l : cube_levels(4, 1)) levels.push_back(l);
  for (std::size_t j = 0; j < slab.size(); ++j)
    levels.push_back({std::ldexp(1.0, int(j)), slab[j]});
  std::vector<Counts> spine{{17, 16, 16}};
  spine.insert(spine.end(), slab.begin(), slab.end());

  const TreeQuality q = quality_of(lattice(17, 16, 16));
  expect_quality(q, expected(levels, 4352, spine));
  EXPECT_DOUBLE_EQ(q.thin_fraction, 127.0 / 4351);
  EXPECT_EQ(q.right_spine_length, 9u);

  const TreeQuality cube = quality_of(lattice(16, 16, 16));
  EXPECT_GT(q.area_weighted_aspect, cube.area_weighted_aspect);
  EXPECT_GT(q.right_spine_aspect, 4 * cube.right_spine_aspect);
}

uint64_t thin_boxes(const TreeQuality& q, uint64_t n) {
  return uint64_t(std::llround(q.thin_fraction * double(n - 1)));
}

// The homework's own scene at N = 2^16 and 2^16 + 2^11, by estimates from its shape. The right
// slab is 2^11 / N = 0.030 of the cube thick, 0.043 with the spheres' radius (0.25 / cbrt(N) =
// 0.006). Its subtree's boxes of 16 or more spheres (levels 0 to 7 below the slab, 255 boxes)
// span at least about 0.13 of y and z but at most that thickness of x (less after each split on
// x: 0.028, then 0.020), an aspect of 6.9 or more, while the left, a tree of 2^16 like the other,
// differs from it by tens of thin boxes: at least 255 thin boxes more. The slab and its first
// child (aspect about 24) hold about 30% of the right spine's area, which alone gives the spine
// an aspect near 7; at 2^16 the spine's boxes are halves of one another, of aspect under 2.5. The
// slab's subtree, about 400 of area times aspect over 35 of area, against about 840 over 470 in
// the rest of the tree, raises the area-weighted aspect from about 1.8 to about 2.4.
TEST(ThinBoxes, UniformSceneFarFromAPowerOfTwo) {
  constexpr uint64_t kPower = 1u << 16, kMore = kPower + (1u << 11);
  const Scene power_scene = make_uniform_scene(kPower), more_scene = make_uniform_scene(kMore);
  const TreeQuality power = quality_of(power_scene.spheres), more = quality_of(more_scene.spheres);
  EXPECT_GE(thin_boxes(more, kMore), thin_boxes(power, kPower) + 255);
  EXPECT_LT(power.right_spine_aspect, 2.5);
  EXPECT_GT(more.right_spine_aspect, 5.0);
  EXPECT_EQ(power.right_spine_length, 16u);
  EXPECT_EQ(more.right_spine_length, 12u);  // the root, then the slab's 2^11 leaves: 11 levels
  EXPECT_GT(more.area_weighted_aspect, 1.2 * power.area_weighted_aspect);
}

// One sphere more than a power of two leaves the root's right a single leaf: no box there to
// be thin, so pairs (2^k, 2^k + 1) cannot show the effect.
TEST(ThinBoxes, OneSphereMoreHasNoRightSubtree) {
  for (const uint64_t n : {1025u, 4097u, 65537u}) {
    const Scene scene = make_uniform_scene(n);
    const TreeQuality q = quality_of(scene.spheres);
    EXPECT_EQ(q.right_spine_length, 1u) << n;
    EXPECT_LT(q.right_spine_aspect, 1.5) << n;  // the root: the whole scene's nearly cubic box
  }
}

}  // namespace
}  // namespace bvhlab
