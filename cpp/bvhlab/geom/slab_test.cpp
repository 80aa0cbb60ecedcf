#include "bvhlab/geom/slab.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>
#include <utility>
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

/* SlabTwice of every box test must answer as the test itself, bit for bit: it times the box test
   in situ only if the traversal it is put in goes exactly where the test's own goes. */
template <class Slab>
class SlabTwiceTest : public testing::Test {};
TYPED_TEST_SUITE(SlabTwiceTest, AllSlabs);

/* Ray-box pairs of every kind the tests above draw: exact touches of faces, edges and corners,
   signed zeros, origins on face planes, cut intervals, and random floats. */
std::vector<std::pair<Aabb, Ray>> edge_and_random_pairs() {
  std::vector<std::pair<Aabb, Ray>> pairs;
  SplitMix64 rng(23);
  const float dirs[] = {-2, -1, -0.5f, -0.0f, 0.0f, 0.5f, 1, 2};
  const auto pick = [&](int lo, int n) { return float(int(rng.next() % n) + lo); };
  for (int i = 0; i < 100000; ++i) {
    Aabb box;
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = pick(-2, 4);
      box.hi[a] = box.lo[a] + pick(0, 4);
    }
    Ray ray{{pick(-6, 13) * 0.5f, pick(-6, 13) * 0.5f, pick(-6, 13) * 0.5f},
            {dirs[rng.next() % 8], dirs[rng.next() % 8], dirs[rng.next() % 8]}};
    if (rng.next() % 4 == 0) ray.tmin = pick(0, 8) * 0.25f;
    if (rng.next() % 4 == 0) ray.tmax = pick(0, 16) * 0.25f;
    pairs.push_back({box, ray});
  }
  for (int i = 0; i < 100000; ++i) {
    const Vec3 a = test::uniform_point(rng, -2, 2), b = test::uniform_point(rng, -2, 2);
    const Aabb box{{std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)},
                   {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)}};
    Ray ray{test::uniform_point(rng, -4, 4), test::random_direction(rng)};
    const int axis = int(rng.next() % 3);
    if (i % 8 == 0) ray.dir[axis] = (i & 8) != 0 ? -0.0f : 0.0f;
    if (i % 5 == 0) ray.origin[axis] = (i & 16) != 0 ? box.lo[axis] : box.hi[axis];
    if (i % 7 == 0) ray.tmax = test::uniform(rng, 0, 4);
    pairs.push_back({box, ray});
  }
  return pairs;
}

TYPED_TEST(SlabTwiceTest, AnswersAsItsBoxTestBitForBit) {
  const std::vector<std::pair<Aabb, Ray>> pairs = edge_and_random_pairs();
  int hits = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& [box, ray] = pairs[i];
    const RayInv inv(ray);
    const float once = TypeParam::entry(box, inv, ray.tmin, ray.tmax);
    const float twice = SlabTwice<TypeParam>::entry(box, inv, ray.tmin, ray.tmax);
    ASSERT_EQ(std::bit_cast<uint32_t>(twice), std::bit_cast<uint32_t>(once)) << "pair " << i;
    hits += once != kInf;
  }
  EXPECT_GT(hits, int(pairs.size()) / 50);  // hits and misses both
  EXPECT_LT(hits, int(pairs.size()) * 19 / 20);
}

/* A box test that counts its calls, to see SlabTwice make two. */
struct CountingSlab {
  static inline int calls = 0;
  static float entry(const Aabb& box, const RayInv& r, float tmin, float tmax) {
    ++calls;
    return SlabWilliams::entry(box, r, tmin, tmax);
  }
};

TEST(SlabTwice, EvaluatesItsBoxTestTwice) {
  const RayInv ray(Ray{{0, 1.5f, 1.5f}, {1, 0, 0}});
  CountingSlab::calls = 0;
  EXPECT_EQ(SlabTwice<CountingSlab>::entry(kUnitBox, ray, 0, kInf), 1.0f);
  EXPECT_EQ(CountingSlab::calls, 2);
  EXPECT_EQ(SlabTwice<CountingSlab>::entry(kUnitBox, ray, 0, 0.5f), kInf);
  EXPECT_EQ(CountingSlab::calls, 4);
}

}  // namespace
}  // namespace bvhlab
