#include "bvhlab/trace/sorted.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

std::vector<Ray> random_rays(std::size_t n, uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<Ray> rays(n);
  for (Ray& r : rays) r = {test::uniform_point(rng, -1, 2), test::random_direction(rng)};
  return rays;
}

// The octant is the key's top: its bits are the direction's signs, with -0 as +0; below it the
// Morton code puts x lowest, and the corners of the bounds are the first and last cells.
TEST(CoherenceKey, OctantAboveMortonCode) {
  const Vec3 lo{0, 0, 0}, scale{1024, 1024, 1024};
  const auto key = [&](Vec3 o, Vec3 d) { return coherence_key(Ray{o, d}, lo, scale); };
  EXPECT_EQ(key({0, 0, 0}, {1, 1, 1}), 0u);
  EXPECT_EQ(key({0, 0, 0}, {-1, 1, 1}) >> 30, 1u);
  EXPECT_EQ(key({0, 0, 0}, {1, 1, -1}) >> 30, 4u);
  EXPECT_EQ(key({0, 0, 0}, {-0.0f, -0.0f, -0.0f}), 0u);
  EXPECT_EQ(key({1.5f / 1024, 0, 0}, {1, 0, 0}), 1u);
  EXPECT_EQ(key({0, 1.5f / 1024, 0}, {1, 0, 0}), 2u);
  EXPECT_EQ(key({0, 0, 1.5f / 1024}, {1, 0, 0}), 4u);
  EXPECT_EQ(key({1, 1, 1}, {1, 0, 0}), (uint64_t{1} << 30) - 1);
  // Outside the bounds and NaN are clamped, never another octant.
  EXPECT_EQ(key({-5, 7, std::nanf("")}, {1, 0, 0}), key({0, 1, 0}, {1, 0, 0}));
}

// A permutation, in key order within each piece (whose bounds are its own), whatever the thread
// count; every ray kept, those with infinite or NaN origins too.
TEST(CoherentOrder, IsAPermutationByKeyForAnyThreadCount) {
  for (const std::size_t n :
       {std::size_t{0}, std::size_t{1}, std::size_t{1000}, std::size_t{3 * (1 << 16) + 12345}}) {
    std::vector<Ray> rays = random_rays(n, n + 1);
    if (n > 10) {
      rays[3].origin.x = std::numeric_limits<float>::infinity();
      rays[4].origin.y = std::nanf("");
      rays[5].dir = {0, 0, 0};
    }
    const Buffer<std::size_t> order = coherent_order(rays, 1);
    EXPECT_EQ(coherent_order(rays, 2), order);
    EXPECT_EQ(coherent_order(rays, 3), order);
    std::vector<std::size_t> sorted(order.begin(), order.end());
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i);
    for (std::size_t i = 1; i < n; ++i) {
      if (i % (1 << 16) == 0) continue;  // a new piece starts
      const Ray& a = rays[order[i - 1]];
      const Ray& b = rays[order[i]];
      const auto octant = [](const Ray& r) {
        return int(std::signbit(r.dir.x + 0.0f)) | int(std::signbit(r.dir.y + 0.0f)) << 1 |
               int(std::signbit(r.dir.z + 0.0f)) << 2;
      };
      ASSERT_LE(octant(a), octant(b)) << i;
      if (octant(a) == octant(b) && order[i - 1] > order[i]) {
        // Ties keep index order, so a step back in index is a step up in Morton code: the
        // origins then differ.
        ASSERT_FALSE(a.origin.x == b.origin.x && a.origin.y == b.origin.y &&
                     a.origin.z == b.origin.z)
            << i;
      }
    }
  }
}

// Sorting gathers rays alike: consecutive rays of a sorted random batch start nearer each other
// than those of the batch as it came, by a factor of five at least.
TEST(CoherentOrder, PutsNearbyOriginsTogether) {
  const std::vector<Ray> rays = random_rays(100000, 3);
  const Buffer<std::size_t> order = coherent_order(rays);
  double before = 0, after = 0;
  for (std::size_t i = 1; i < rays.size(); ++i) {
    const Vec3 d0 = rays[i].origin - rays[i - 1].origin;
    const Vec3 d1 = rays[order[i]].origin - rays[order[i - 1]].origin;
    before += std::sqrt(dot(d0, d0)), after += std::sqrt(dot(d1, d1));
  }
  EXPECT_LT(after, before / 5);
}

}  // namespace
}  // namespace bvhlab
