#include "traverse_bvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bvh_testing.h"
#include "testing.h"
#include "trace_rays.h"
#include "traverse_wide.h"

namespace bvhlab {
namespace {

/* One builder's tree in one configuration, binary and wide, with its leaf-ordered spheres. */
struct Trees {
  std::string name;
  Bvh bvh;
  WideBvh wide;
  std::vector<Sphere> leaf_spheres;

  BvhView view() const { return {bvh.nodes, bvh.prim_ids, leaf_spheres}; }
  WideView wide_view() const { return {wide.nodes, wide.prim_ids, leaf_spheres}; }
};

std::vector<Trees> all_trees(std::span<const Sphere> spheres) {
  const std::vector<Aabb> boxes = test::sphere_boxes(spheres);
  std::vector<Trees> out;
  for (const BvhBuilderInfo& b : bvh_builders()) {
    for (const BvhConfig& config : test::test_configs()) {
      Bvh bvh = b.build(boxes, config);
      WideBvh wide = collapse_to_wide(bvh);
      std::vector<Sphere> leaf = bvh_leaf_spheres(bvh.prim_ids, spheres);
      out.push_back({std::string(b.name) + "/leaf" + std::to_string(config.max_leaf_size),
                     std::move(bvh), std::move(wide), std::move(leaf)});
    }
  }
  return out;
}

/* Every traversal this CPU can run, as (name, ray -> hit) over one tree. */
template <class Fn>
void for_each_traversal(const Trees& t, Fn fn) {
  fn(t.name + " binary", [&](const Ray& r) { return trace_bvh_fast(t.view(), r); });
  fn(t.name + " binary counted", [&](const Ray& r) {
    TraversalStats s;
    return trace_bvh_counted(t.view(), r, s);
  });
  for (const WideTraversal& w : wide_traversals()) {
    if (!w.supported()) continue;
    fn(t.name + " " + std::string(w.name), [&](const Ray& r) { return w.trace(t.wide_view(), r); });
    fn(t.name + " " + std::string(w.name) + " counted", [&](const Ray& r) {
      TraversalStats s;
      return w.trace_counted(t.wide_view(), r, s);
    });
  }
}

/* The float brute force bit for bit (prim and t), and the double one unless `allow_ill` and the
   ray is ill-conditioned; returns the failures. */
int mismatches(std::span<const Sphere> spheres, std::span<const Ray> rays, std::span<const Hit> got,
               std::span<const test::Reference> refs, bool allow_ill, const std::string& what,
               int& ill) {
  int failures = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Hit& fb = refs[i].fb;
    const bool float_ok = got[i].prim == fb.prim && (fb.prim == kNoHit || got[i].t == fb.t);
    const bool double_ok = got[i].prim == refs[i].db.prim;
    if (float_ok && double_ok) continue;
    if (float_ok && allow_ill && ill_conditioned(spheres, rays[i], got[i].prim, refs[i].db.prim)) {
      ++ill;
      continue;
    }
    if (++failures <= 5)
      ADD_FAILURE() << what << " ray " << i << ": got " << got[i].prim << " t " << got[i].t
                    << ", float brute " << fb.prim << " t " << fb.t << ", double brute "
                    << refs[i].db.prim;
  }
  return failures;
}

class BvhTraversal : public testing::TestWithParam<uint32_t> {};

INSTANTIATE_TEST_SUITE_P(SceneSizes, BvhTraversal,
                         testing::Values(1, 2, 3, 7, 8, 9, 1000, 1023, 1025, 4096));

// Exact on every pixel: no allowance for ill-conditioning, as the homework tree's test.
TEST_P(BvhTraversal, EveryPixelMatchesBruteForce) {
  const Scene scene = make_uniform_scene(GetParam());
  const std::span<const Sphere> spheres = scene.spheres;
  const Camera camera = test::small_camera();
  const std::vector<Ray> rays = test::camera_rays(camera);
  const std::vector<test::Reference> refs = test::references(spheres, rays);
  int ill = 0;
  for (const Trees& t : all_trees(spheres)) {
    for_each_traversal(t, [&](const std::string& what, auto trace) {
      const Frame frame = trace_frame_with(camera, trace);
      EXPECT_EQ(mismatches(spheres, rays, frame.hits, refs, false, what, ill), 0) << what;
    });
  }
}

TEST_P(BvhTraversal, StressRaysMatchBruteForce) {
  const Scene scene = make_uniform_scene(GetParam());
  const std::span<const Sphere> spheres = scene.spheres;
  const std::vector<Ray> rays = test::hard_rays(spheres, GetParam());
  const std::vector<test::Reference> refs = test::references(spheres, rays);
  int ill = 0, total = 0;
  for (const Trees& t : all_trees(spheres)) {
    for_each_traversal(t, [&](const std::string& what, auto trace) {
      std::vector<Hit> hits;
      for (const Ray& r : rays) hits.push_back(trace(r));
      EXPECT_EQ(mismatches(spheres, rays, hits, refs, true, what, ill), 0) << what;
      total += int(rays.size());
    });
  }
  EXPECT_LE(ill, total / 1000) << "too many rays excused as ill-conditioned";
}

// Each sphere twice, at i and i + n: every hit is an exact tie, which goes to the lower index.
TEST(BvhTraversal, DuplicateSpheresTieToTheLowerIndex) {
  const Scene base = make_uniform_scene(500);
  std::vector<Sphere> spheres(base.spheres.begin(), base.spheres.end());
  spheres.insert(spheres.end(), base.spheres.begin(), base.spheres.end());
  const Camera camera = test::small_camera();
  const std::vector<Ray> rays = test::camera_rays(camera);
  const std::vector<test::Reference> refs = test::references(spheres, rays);
  int ill = 0;
  for (const Trees& t : all_trees(spheres)) {
    for_each_traversal(t, [&](const std::string& what, auto trace) {
      const Frame frame = trace_frame_with(camera, trace);
      EXPECT_EQ(mismatches(spheres, rays, frame.hits, refs, false, what, ill), 0) << what;
      for (const Hit& h : frame.hits) ASSERT_TRUE(h.prim == kNoHit || h.prim < 500) << what;
    });
  }
}

TEST(BvhTraversal, EmptyTreeMisses) {
  const Ray ray{{0, 0, 0}, {0, 0, 1}};
  EXPECT_EQ(trace_bvh_fast({}, ray).prim, kNoHit);
  for (const WideTraversal& w : wide_traversals()) {
    if (w.supported()) {
      EXPECT_EQ(w.trace({}, ray).prim, kNoHit) << w.name;
    }
  }
}

TEST(BvhTraversal, WideRegistryHasAScalarFallback) {
  ASSERT_NE(find_wide_traversal("wide8_scalar"), nullptr);
  EXPECT_TRUE(find_wide_traversal("wide8_scalar")->supported());
  EXPECT_TRUE(fastest_wide_traversal().supported());
  EXPECT_EQ(find_wide_traversal("wide4"), nullptr);
}

}  // namespace
}  // namespace bvhlab
