#include "bvhlab/homework/traverse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "bvhlab/geom/camera.h"
#include "bvhlab/geom/rng.h"
#include "bvhlab/homework/build.h"
#include "bvhlab/scene/scene.h"
#include "bvhlab/testing/testing.h"
#include "bvhlab/trace/trace.h"

namespace bvhlab {
namespace {

constexpr int kMaxReported = 5;  // mismatches printed in full; the rest are only counted

/* Compares traversal hits with both brute forces. The float one must match bit for bit (any
   difference is a culling bug); the double one must match unless `allow_ill` and the ray is
   ill-conditioned, which is counted. */
struct Comparer {
  std::span<const Sphere> spheres;  // in scene order: hits name scene indices
  std::span<const Node> nodes;
  bool allow_ill;
  int failures = 0, ill = 0;

  void check(const Ray& ray, const Hit& got, const test::Reference& ref, const std::string& what) {
    const Hit& fb = ref.fb;
    const RefHit& db = ref.db;
    const bool float_ok =
        got.prim == fb.prim && (got.prim == kNoHit || (got.t == fb.t && got.leaf < nodes.size() &&
                                                       nodes[got.leaf].prim() == got.prim));
    const bool double_ok =
        got.prim == db.prim &&
        (got.prim == kNoHit || std::abs(got.t - db.t) <= 1e-4 * std::abs(db.t) + 1e-6);
    if (float_ok && double_ok) return;
    const bool ill_ok = float_ok && allow_ill && ill_conditioned(spheres, ray, got.prim, db.prim);
    std::ostringstream msg;
    msg << what << ": traversal (" << got.prim << ", t " << got.t << "), float brute (" << fb.prim
        << ", " << fb.t << "), double brute (" << db.prim << ", " << db.t << ") origin ("
        << ray.origin.x << ", " << ray.origin.y << ", " << ray.origin.z << ") dir (" << ray.dir.x
        << ", " << ray.dir.y << ", " << ray.dir.z << ")";
    if (ill_ok) {
      if (++ill <= kMaxReported) std::printf("ill-conditioned, excused: %s\n", msg.str().c_str());
    } else if (++failures <= kMaxReported) {
      ADD_FAILURE() << msg.str();
    }
  }
  /* Traces every ray through `view` as one batch and checks it; and the same batch as an
     any-hit query, which must be occluded exactly where the float brute force hits, by a sphere
     the ray hits at the t given. */
  void check_all(const Traversal& traversal, const SceneView& view, std::span<const Ray> rays,
                 std::span<const test::Reference> refs, const std::string& what) {
    const std::vector<Hit> hits = test::trace_all(traversal, view, rays);
    for (std::size_t i = 0; i < rays.size(); ++i)
      check(rays[i], hits[i], refs[i], what + " ray " + std::to_string(i));
    const std::vector<Hit> any = test::trace_all(traversal, view, rays, Query::any);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const bool ok = (any[i].prim != kNoHit) == (refs[i].fb.prim != kNoHit) &&
                      (any[i].prim == kNoHit ||
                       any[i].t == intersect(spheres[any[i].prim], rays[i], rays[i].tmax));
      if (!ok && ++failures <= kMaxReported)
        ADD_FAILURE() << what << " any-hit ray " << i << ": " << any[i].prim << " (t " << any[i].t
                      << "), float brute " << refs[i].fb.prim;
    }
  }
};

/* What each test runs: every builder's tree with the homework's traversal, and every registered
   traversal of the homework tree, with every box test, on the homework builder's tree. */
struct Config {
  std::size_t builder;
  const Traversal* traversal;
  std::string name;
};

std::vector<Config> configs() {
  std::vector<Config> out;
  for (std::size_t b = 0; b < builders().size(); ++b)
    out.push_back({b, &test::recursive(), std::string(builders()[b].name) + " recursive"});
  for (const Traversal* t : test::lines_of(TreeKind::homework))
    if (t != &test::recursive())
      out.push_back({0, t,
                     std::string(builders()[0].name) + " " + std::string(t->name) + "/" +
                         std::string(t->slab)});
  return out;
}

using test::recursive;
using test::small_camera;

class TraverseVsBruteForce : public testing::TestWithParam<uint32_t> {};

INSTANTIATE_TEST_SUITE_P(SceneSizes, TraverseVsBruteForce,
                         testing::Values(1, 2, 3, 7, 8, 9, 1000, 1023, 1025, 4096));

// The image test is exact: every pixel, every builder, no allowance for ill-conditioning.
TEST_P(TraverseVsBruteForce, EveryPixelMatchesDoublePrecision) {
  const test::TestScene s(GetParam());
  const Camera camera = small_camera();
  const std::vector<Ray> rays = test::camera_rays(camera);
  const std::vector<test::Reference> refs = test::references(s.spheres, rays);
  for (const Config& c : configs()) {
    Comparer cmp{s.spheres, s.trees[c.builder].nodes, false};
    const Frame frame = trace_frame(s.view(c.builder), camera, *c.traversal);
    ASSERT_EQ(frame.hits.size(), rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i)
      cmp.check(rays[i], frame.hits[i], refs[i], c.name + " pixel " + std::to_string(i));
    EXPECT_EQ(cmp.failures, 0) << c.name;
  }
}

/* Rays at one tree's interior node boxes: at corners and edges, and from points on faces. */
std::vector<Ray> node_box_rays(std::span<const Node> nodes, uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<Ray> rays;
  for (int i = 0; nodes.size() >= 2 && i < 300; ++i) {
    const Aabb box = nodes[rng.next() % (nodes.size() - 1)].box;
    rays.push_back(test::aimed_at(rng, test::uniform_point(rng, -1, 2), box, i & 1));
    Vec3 o;
    for (int a = 0; a < 3; ++a) o[a] = test::uniform(rng, box.lo[a], box.hi[a]);
    const int a = int(rng.next() % 3);
    o[a] = (rng.next() & 1) != 0 ? box.lo[a] : box.hi[a];
    rays.push_back({o, test::random_direction(rng)});
  }
  return rays;
}

TEST_P(TraverseVsBruteForce, HardRaysMatchBruteForce) {
  const test::TestScene s(GetParam());
  const std::vector<Ray> rays = test::hard_rays(s.spheres, GetParam());
  const std::vector<test::Reference> refs = test::references(s.spheres, rays);
  int ill = 0, total = 0;
  std::vector<std::vector<Ray>> node_rays;  // and their references, one set per tree
  std::vector<std::vector<test::Reference>> node_refs;
  for (std::size_t b = 0; b < builders().size(); ++b) {
    node_rays.push_back(node_box_rays(s.trees[b].nodes, GetParam() * 31 + b));
    node_refs.push_back(test::references(s.spheres, node_rays.back()));
  }
  for (const Config& c : configs()) {
    const SceneView view = s.view(c.builder);
    Comparer cmp{s.spheres, s.trees[c.builder].nodes, true};
    cmp.check_all(*c.traversal, view, rays, refs, c.name);
    cmp.check_all(*c.traversal, view, node_rays[c.builder], node_refs[c.builder],
                  c.name + " node-box");
    EXPECT_EQ(cmp.failures, 0) << c.name;
    ill += cmp.ill;
    total += int(rays.size() + node_rays[c.builder].size());
  }
  EXPECT_LE(ill, total / 1000) << "too many rays excused as ill-conditioned";
  if (ill > 0) std::printf("n=%u: %d of %d rays ill-conditioned\n", GetParam(), ill, total);
}

TEST(Traversal, SpheresInLeafOrderFollowTheLeaves) {
  const test::TestScene s(1025);
  for (std::size_t b = 0; b < builders().size(); ++b) {
    const Buffer<Node>& nodes = s.trees[b].nodes;
    ASSERT_EQ(s.leaf_spheres[b].size(), nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const Sphere& want = s.spheres[nodes[i].prim()];
      const Sphere& got = s.leaf_spheres[b][i];
      ASSERT_TRUE(got.center.x == want.center.x && got.center.y == want.center.y &&
                  got.center.z == want.center.z && got.radius == want.radius)
          << builders()[b].name << " leaf " << i;
    }
  }
}

// Each sphere twice, at indices i and i + n: every hit is an exact tie, which must go to the
// lower index.
TEST(Traversal, DuplicateSpheresTieToTheLowerIndex) {
  constexpr uint32_t n = 500;
  const Scene base = make_uniform_scene(n);
  std::vector<Sphere> spheres(base.spheres.begin(), base.spheres.end());
  spheres.insert(spheres.end(), base.spheres.begin(), base.spheres.end());
  const test::TestScene s(spheres);
  const Camera camera = small_camera();
  const std::vector<Ray> rays = test::camera_rays(camera);
  const std::vector<test::Reference> refs = test::references(s.spheres, rays);
  for (const Config& c : configs()) {
    Comparer cmp{s.spheres, s.trees[c.builder].nodes, false};
    const Frame frame = trace_frame(s.view(c.builder), camera, *c.traversal);
    for (std::size_t i = 0; i < frame.hits.size(); ++i) {
      const Hit& hit = frame.hits[i];
      if (hit.prim != kNoHit) {
        ASSERT_LT(hit.prim, n) << c.name << " pixel " << i;
      }
      cmp.check(rays[i], hit, refs[i], c.name + " pixel " + std::to_string(i));
    }
    EXPECT_EQ(cmp.failures, 0) << c.name;
    EXPECT_GT(hit_pixels(frame.hits), 0u);
  }
}

// Culling must compare a box's entry with the nearest hit so far exactly. Here a small sphere A
// is hit at its pole, where the ray enters A's box (and any box whose face A touches), and a
// large sphere B, with a different lower corner so it sits elsewhere in the tree, is hit 2e-6
// further on: a culling test with any slack (entry against 0.99999 t, say) loses A.
TEST(Traversal, NearTiesAtBoxFacesAreNotCulled) {
  std::vector<Sphere> spheres;
  std::vector<Ray> rays;
  SplitMix64 rng(99);
  constexpr float r = 0.02f;  // and few pairs, so that few rays are blocked by other pairs
  for (int k = 0; k < 150; ++k) {
    const Vec3 c = test::uniform_point(rng, 0, 1);
    const int axis = int(rng.next() % 3);
    const float sign = (rng.next() & 1) != 0 ? 1.0f : -1.0f;
    Vec3 e{0, 0, 0};
    e[axis] = sign;
    const Vec3 pole = c - r * e;  // the first point of A on a ray along e
    const float big = r * test::uniform(rng, 1.5f, 3);
    const Sphere a{c, r}, b{pole + (big + 4e-6f) * e, big};
    const bool a_first = (rng.next() & 1) != 0;  // either may have the lower index
    spheres.push_back(a_first ? a : b);
    spheres.push_back(a_first ? b : a);
    rays.push_back({pole - 2.0f * e, test::axis_direction(rng, axis, sign)});
  }
  const test::TestScene s(spheres);
  const std::vector<test::Reference> refs = test::references(s.spheres, rays);
  int a_nearest = 0;
  for (const Config& c : configs()) {
    Comparer cmp{s.spheres, s.trees[c.builder].nodes, false};
    const std::vector<Hit> hits = test::trace_all(*c.traversal, s.view(c.builder), rays);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Hit& hit = hits[i];
      cmp.check(rays[i], hit, refs[i], c.name + " ray " + std::to_string(i));
      a_nearest += hit.prim / 2 == i && s.spheres[hit.prim].radius == r;
    }
    EXPECT_EQ(cmp.failures, 0) << c.name;
  }
  // The construction must work: A, not B or another pair in front, is mostly what rays see.
  EXPECT_GT(a_nearest, int(configs().size() * rays.size()) / 2);
}

TEST(Traversal, EmptySceneMisses) {
  for (const Config& c : configs())
    for (const Query q : kQueries)
      EXPECT_EQ(trace_one(*c.traversal, SceneView{}, Ray{{0, 0, 0}, {0, 0, 1}}, q).prim, kNoHit)
          << c.name;
}

}  // namespace
}  // namespace bvhlab
