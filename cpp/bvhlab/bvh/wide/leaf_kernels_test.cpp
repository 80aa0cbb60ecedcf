#include "bvhlab/bvh/wide/leaf_kernels.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "bvhlab/bvh/traverse.h"
#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

/* Spheres in [0, 1]^3, some of them twins (the same sphere twice, so exact ties in t), and rays
   from outside, from inside spheres, with tmin > 0 and short tmax, all through the leaf. */
struct Leaves {
  std::vector<Sphere> spheres;
  std::vector<uint32_t> prim_ids;
  std::vector<Ray> rays;
};

Leaves make_leaves(SplitMix64& rng, std::size_t n) {
  Leaves l;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && rng.next() % 5 == 0) {
      l.spheres.push_back(l.spheres[rng.next() % i]);
    } else {
      l.spheres.push_back({test::uniform_point(rng, 0, 1), test::uniform(rng, 0.02f, 0.3f)});
    }
    l.prim_ids.push_back(uint32_t(rng.next() % 100000));
  }
  for (int i = 0; i < 3000; ++i) {
    const Sphere& s = l.spheres[rng.next() % n];
    const Vec3 to = s.center + Vec3{test::uniform(rng, -0.1f, 0.1f), 0, 0};
    Ray r;
    r.origin = i % 3 == 0 ? s.center : test::uniform_point(rng, -1, 2);
    r.dir = i % 3 == 0 ? test::random_direction(rng) : normalize(to - r.origin);
    if (i % 7 == 0) r.tmin = test::uniform(rng, 0, 1);
    if (i % 5 == 0) r.tmax = test::uniform(rng, 0, 2);
    l.rays.push_back(r);
  }
  return l;
}

// Every leaf size from 1 to 20 (past one block of 16), every start in the array (the last
// spheres of it included), from an empty best and from one already found: the lanes give the
// scalar loop's hit, bit for bit, and any-hit its sphere.
TEST(SphereLanes16, IsTheScalarLeafTest) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "this CPU lacks AVX-512";
  SplitMix64 rng(11);
  const Leaves l = make_leaves(rng, 40);
  NoStats none;
  int hits = 0;
  for (uint32_t count = 1; count <= 20; ++count) {
    for (uint32_t first = 0; first + count <= l.spheres.size(); first += 3) {
      for (const Ray& ray : l.rays) {
        for (const bool found : {false, true}) {
          Hit start{ray.tmax, kNoHit, kNoHit};
          if (found) start = {test::uniform(rng, 0, 1.5f), 50000, 7};
          for (const Query q : kQueries) {
            Hit want = start, got = start;
            const bool want_done = q == Query::closest
                                       ? test_bvh_leaf<Query::closest>(l.prim_ids, l.spheres, first,
                                                                       count, ray, want, none)
                                       : test_bvh_leaf<Query::any>(l.prim_ids, l.spheres, first,
                                                                   count, ray, want, none);
            const bool got_done = q == Query::closest
                                      ? SphereLanes16::leaf<Query::closest>(
                                            l.prim_ids, l.spheres, first, count, ray, got, none)
                                      : SphereLanes16::leaf<Query::any>(
                                            l.prim_ids, l.spheres, first, count, ray, got, none);
            ASSERT_EQ(got_done, want_done) << "count " << count << " first " << first;
            ASSERT_EQ(got.prim, want.prim) << "count " << count << " first " << first;
            ASSERT_EQ(got.leaf, want.leaf);
            ASSERT_EQ(got.t, want.t);
            hits += got.prim != start.prim ? 1 : 0;
          }
        }
      }
    }
  }
  EXPECT_GT(hits, 100000) << "the rays must hit the leaves often";
}

// It counts each sphere it tests: the whole leaf, or up to the block of the first hit.
TEST(SphereLanes16, CountsTheSpheresOfTheLeaf) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "this CPU lacks AVX-512";
  const std::vector<Sphere> spheres(20, Sphere{{0, 0, 5}, 1});
  const std::vector<uint32_t> ids(20, 0);
  const Ray misses{{0, 0, 0}, {0, 1, 0}}, hits{{0, 0, 0}, {0, 0, 1}};
  for (const auto& [ray, query, want] :
       {std::tuple{misses, Query::closest, 20u}, std::tuple{misses, Query::any, 20u},
        std::tuple{hits, Query::closest, 20u}, std::tuple{hits, Query::any, 16u}}) {
    TraversalStats stats;
    Hit best{ray.tmax, kNoHit, kNoHit};
    if (query == Query::closest)
      SphereLanes16::leaf<Query::closest>(ids, spheres, 0, 20, ray, best, stats);
    else
      SphereLanes16::leaf<Query::any>(ids, spheres, 0, 20, ray, best, stats);
    EXPECT_EQ(stats.sphere_tests, want);
  }
}

}  // namespace
}  // namespace bvhlab
