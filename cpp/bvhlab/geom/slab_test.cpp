#include "bvhlab/geom/slab.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>
#include <vector>

#include "bvhlab/geom/reference.h"
#include "bvhlab/geom/rng.h"
#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

/* The double-precision box test every variant must agree with (reference.h). */
RefBoxEntry reference(const Aabb& box, const Ray& ray, double tmin, double tmax) {
  return box_entry_double(box, ray, tmin, tmax);
}

const Aabb kUnitBox{{1, 1, 1}, {2, 2, 2}};

/* Every box test must give the same answers: SlabWilliams is the homework's, the rest are the
   other variants of Slabs. */
template <class Slab>
class SlabTest : public testing::Test {
 public:
  static float entry(const Aabb& box, const Ray& ray) {
    return entry(box, ray, ray.tmin, ray.tmax);
  }
  static float entry(const Aabb& box, const Ray& ray, float tmin, float tmax) {
    return Slab::entry(box, RayInv(ray), tmin, tmax);
  }
};

/* Every box test of slab.h's Slabs, the registry's, so none goes untested. */
template <class Tuple>
struct TypesOf;
template <class... S>
struct TypesOf<std::tuple<S...>> {
  using type = testing::Types<S...>;
};
using AllSlabs = TypesOf<Slabs>::type;
TYPED_TEST_SUITE(SlabTest, AllSlabs);

TYPED_TEST(SlabTest, AxisParallelRaysWithSignedZeros) {
  using F = TestFixture;
  for (const float zx : {0.0f, -0.0f}) {
    for (const float zy : {0.0f, -0.0f}) {
      SCOPED_TRACE(testing::Message() << "zero components " << zx << ", " << zy);
      const Vec3 dir{zx, zy, 1};
      EXPECT_EQ(F::entry(kUnitBox, {{1.5f, 1.5f, 0}, dir}), 1.0f);
      EXPECT_EQ(F::entry(kUnitBox, {{0.5f, 1.5f, 0}, dir}), kInf);  // beside the x slab
      EXPECT_EQ(F::entry(kUnitBox, {{2.5f, 1.5f, 0}, dir}), kInf);
      EXPECT_EQ(F::entry(kUnitBox, {{1.5f, 0.5f, 0}, dir}), kInf);
      // In a slab plane: 0 * inf = NaN must leave the interval alone.
      EXPECT_EQ(F::entry(kUnitBox, {{1, 1.5f, 0}, dir}), 1.0f);
      EXPECT_EQ(F::entry(kUnitBox, {{2, 1.5f, 0}, dir}), 1.0f);
      EXPECT_EQ(F::entry(kUnitBox, {{1, 2, 0}, dir}), 1.0f);  // along an edge
      EXPECT_EQ(F::entry(kUnitBox, {{2, 1, 0}, dir}), 1.0f);
      EXPECT_EQ(F::entry(kUnitBox, {{2, 1, 0}, {zx, zy, -1}}), kInf);  // the box is behind
      EXPECT_EQ(F::entry(kUnitBox, {{std::nextafter(2.0f, 3.0f), 1.5f, 0}, dir}), kInf);
      const Aabb flat{{1, 1, 1}, {1, 2, 2}};  // zero thickness in x
      EXPECT_EQ(F::entry(flat, {{1, 1.5f, 0}, dir}), 1.0f);
      const Aabb point{{1, 1, 1}, {1, 1, 1}};
      EXPECT_EQ(F::entry(point, {{1, 1, 0}, dir}), 1.0f);
    }
  }
}

TYPED_TEST(SlabTest, OriginOnAFacePlane) {
  using F = TestFixture;
  EXPECT_EQ(F::entry(kUnitBox, {{1, 1.5f, 1.5f}, {1, 0, 0}}), 0.0f);   // on the face, going in
  EXPECT_EQ(F::entry(kUnitBox, {{1, 1.5f, 1.5f}, {-1, 0, 0}}), 0.0f);  // touching, going out
  EXPECT_EQ(F::entry(kUnitBox, {{2, 1.5f, 1.5f}, {1, 0, 0}}), 0.0f);
  EXPECT_EQ(F::entry(kUnitBox, {{0, 1.5f, 1.5f}, {1, 0, 0}}),
            1.0f);                                                 // on the face's plane, outside
  EXPECT_EQ(F::entry(kUnitBox, {{1, 0, 1.5f}, {0, 1, 0}}), 1.0f);  // outside, in the x = 1 plane
  EXPECT_EQ(F::entry(kUnitBox, {{1, 0, 1.5f}, {0.5f, 0.5f, 0}}), 2.0f);   // touches edge x=2, y=1
  EXPECT_EQ(F::entry(kUnitBox, {{1, 0, 1.5f}, {-0.5f, 0.5f, 0}}), kInf);  // leaves the x slab first
}

TYPED_TEST(SlabTest, EdgesAndCornersAreInside) {
  using F = TestFixture;
  EXPECT_EQ(F::entry(kUnitBox, {{0, 0, 0}, {1, 1, 1}}), 1.0f);      // enters at a corner
  EXPECT_EQ(F::entry(kUnitBox, {{1, 1, 3}, {1, 1, -1}}), 1.0f);     // touches corner (2, 2, 2) only
  EXPECT_EQ(F::entry(kUnitBox, {{1, 3, 1.5f}, {1, -1, 0}}), 1.0f);  // touches edge x = y = 2 only
  EXPECT_EQ(F::entry(kUnitBox, {{1, 3, 1.5f}, {1, -1, -0.0f}}), 1.0f);
  EXPECT_EQ(F::entry(kUnitBox, {{3, 0, 1.5f}, {-1, 1, 0}}), 1.0f);   // enters at edge x = 2, y = 1
  EXPECT_EQ(F::entry(kUnitBox, {{3, 2, 1.5f}, {-1, -1, 0}}), 1.0f);  // touches that edge only
  // Just past the corner and the edge: a miss, by 2^-10.
  EXPECT_EQ(F::entry(kUnitBox, {{1, 1, 3 + 0x1p-10f}, {1, 1, -1}}), kInf);
  EXPECT_EQ(F::entry(kUnitBox, {{1, 3 + 0x1p-10f, 1.5f}, {1, -1, 0}}), kInf);
}

TYPED_TEST(SlabTest, GrazingFaces) {
  using F = TestFixture;
  EXPECT_EQ(F::entry(kUnitBox, {{0, 2, 1.5f}, {1, 0, 0}}), 1.0f);  // along the y = 2 face
  EXPECT_EQ(F::entry(kUnitBox, {{0, 2, 1.5f}, {1, -0.0f, 0}}), 1.0f);
  EXPECT_EQ(F::entry(kUnitBox, {{0, 1, 1}, {1, 0, 0}}), 1.0f);  // along an edge
  EXPECT_EQ(F::entry(kUnitBox, {{0, std::nextafter(2.0f, 3.0f), 1.5f}, {1, 0, 0}}), kInf);
  EXPECT_EQ(F::entry(kUnitBox, {{0, std::nextafter(1.0f, 0.0f), 1.5f}, {1, 0, 0}}), kInf);
}

TYPED_TEST(SlabTest, IntervalLimits) {
  using F = TestFixture;
  const Ray inside{{1.5f, 1.5f, 1.5f}, {0.6f, 0.8f, 0}};
  EXPECT_EQ(F::entry(kUnitBox, inside), 0.0f);  // the origin is inside: entry is tmin
  EXPECT_EQ(F::entry(kUnitBox, inside, 0.25f, kInf), 0.25f);
  const Ray behind{{3, 1.5f, 1.5f}, {1, 0, 0}};
  EXPECT_EQ(F::entry(kUnitBox, behind), kInf);
  EXPECT_EQ(F::entry(kUnitBox, behind, -10.0f, kInf), -2.0f);
  const Ray ahead{{0, 1.5f, 1.5f}, {1, 0, 0}};
  EXPECT_EQ(F::entry(kUnitBox, ahead, 0, 0.5f), kInf);  // tmax cuts first
  EXPECT_EQ(F::entry(kUnitBox, ahead, 0, 1.0f), 1.0f);  // closed at tmax
  EXPECT_EQ(F::entry(kUnitBox, ahead, 0, std::nextafter(1.0f, 0.0f)), kInf);
  EXPECT_EQ(F::entry(kUnitBox, ahead, 2.0f, kInf), 2.0f);  // touches the exit
  EXPECT_EQ(F::entry(kUnitBox, ahead, 2.5f, kInf), kInf);  // past the box
}

// Small integers, half-integers and power-of-two directions: every float operation is exact, so
// the test must agree with the reference exactly, on every touch of a face, edge and corner.
TYPED_TEST(SlabTest, MatchesReferenceExactlyOnDyadicRays) {
  using F = TestFixture;
  SplitMix64 rng(7);
  const float dirs[] = {-2, -1, -0.5f, -0.0f, 0.0f, 0.5f, 1, 2};
  const auto pick = [&](int lo, int n) { return float(int(rng.next() % n) + lo); };
  int hits = 0, touches = 0;
  constexpr int kRays = 300000;
  for (int i = 0; i < kRays; ++i) {
    Aabb box;
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = pick(-2, 4);
      box.hi[a] = box.lo[a] + pick(0, 4);
    }
    Ray ray{{pick(-6, 13) * 0.5f, pick(-6, 13) * 0.5f, pick(-6, 13) * 0.5f},
            {dirs[rng.next() % 8], dirs[rng.next() % 8], dirs[rng.next() % 8]}};
    if (rng.next() % 4 == 0) ray.tmin = pick(0, 8) * 0.25f;
    if (rng.next() % 4 == 0) ray.tmax = pick(0, 16) * 0.25f;
    const float got = F::entry(box, ray);
    const RefBoxEntry want = reference(box, ray, ray.tmin, ray.tmax);
    hits += want.entry != test::kInf;
    touches += want.entry != test::kInf && want.lo == want.hi;
    ASSERT_EQ(double(got), want.entry) << "ray " << i;
  }
  // The draw must exercise hits, and touches of a face, edge or corner (an interval of one point).
  EXPECT_GT(hits, kRays / 20);
  EXPECT_GT(touches, kRays / 200);
  std::printf("slab %s dyadic: %d hits, %d touches of %d rays\n", TypeParam::kName, hits, touches,
              kRays);
}

// Random floats: the answer may differ from the reference only where the exact interval is
// empty to within float rounding (three roundings a plane: 2e-7 relative).
TYPED_TEST(SlabTest, MatchesReferenceOnRandomRays) {
  using F = TestFixture;
  SplitMix64 rng(11);
  int hits = 0, ill_conditioned = 0;
  constexpr int kRays = 300000;
  for (int i = 0; i < kRays; ++i) {
    const Vec3 a = test::uniform_point(rng, -2, 2), b = test::uniform_point(rng, -2, 2);
    Aabb box{{std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)},
             {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)}};
    Ray ray{test::uniform_point(rng, -4, 4), test::random_direction(rng)};
    const uint64_t r = rng.next();
    if (r % 8 == 0) ray.dir[int(r / 8 % 3)] = (r & 64) != 0 ? -0.0f : 0.0f;
    if (r % 5 == 0)
      ray.origin[int(r / 8 % 3)] = (r & 128) != 0 ? box.lo[int(r / 8 % 3)] : box.hi[int(r / 8 % 3)];
    if (r % 7 == 0) ray.tmax = test::uniform(rng, 0, 4);
    const float got = F::entry(box, ray);
    const RefBoxEntry want = reference(box, ray, ray.tmin, ray.tmax);
    if ((got == kInf) != (want.entry == test::kInf)) {
      const double scale = std::max(std::abs(want.lo), std::abs(want.hi));
      ASSERT_TRUE(std::isfinite(scale) && std::abs(want.hi - want.lo) <= 1e-6 * scale)
          << "ray " << i << " is well-conditioned: " << got << " vs " << want.entry;
      ++ill_conditioned;
      continue;
    }
    if (got == kInf) continue;
    ++hits;
    ASSERT_NEAR(got, want.entry, 1e-6 * std::abs(want.entry)) << "ray " << i;
  }
  EXPECT_GT(hits, kRays / 100);  // the draw must exercise hits, not only misses
  EXPECT_LE(ill_conditioned, kRays / 10000);
  std::printf("slab %s random: %d of %d rays ill-conditioned\n", TypeParam::kName, ill_conditioned,
              kRays);
}

}  // namespace
}  // namespace bvhlab
