#include "bvhlab/bvh/traverse.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bvhlab/bvh/packet/traverse.h"
#include "bvhlab/bvh/wide/traverse.h"
#include "bvhlab/scene/scene_family.h"
#include "bvhlab/testing/bvh_testing.h"
#include "bvhlab/testing/testing.h"
#include "bvhlab/trace/trace_rays.h"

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

/* Rays -> hits, one at a time through a single-ray traversal. */
template <class Trace>
auto each_ray(Trace trace) {
  return [trace](std::span<const Ray> rays) {
    std::vector<Hit> hits;
    for (const Ray& r : rays) hits.push_back(trace(r));
    return hits;
  };
}

/* Rays -> hits, sixteen at a time in the order given through a packet traversal. */
template <class Trace>
auto in_packets(Trace trace) {
  return [trace](std::span<const Ray> rays) {
    std::vector<Hit> hits;
    for (std::size_t i = 0; i < rays.size(); i += kPacketSize) {
      const std::size_t n = std::min<std::size_t>(kPacketSize, rays.size() - i);
      const RayPacket p(rays.subspan(i, n), ~LaneMask{0});
      PacketHits h(p);
      trace(p, h);
      for (std::size_t l = 0; l < n; ++l) hits.push_back(h[int(l)]);
    }
    return hits;
  };
}

/* Every traversal this CPU can run, as (name, rays -> hits) over one tree. */
template <class Fn>
void for_each_traversal(const Trees& t, Fn fn) {
  fn(t.name + " binary", each_ray([&](const Ray& r) { return trace_bvh_fast(t.view(), r); }));
  fn(t.name + " binary counted", each_ray([&](const Ray& r) {
       TraversalStats s;
       return trace_bvh_counted(t.view(), r, s);
     }));
  for (const WideTraversal& w : wide_traversals()) {
    if (!w.supported()) continue;
    const std::string name = t.name + " " + std::string(w.name);
    fn(name, each_ray([&](const Ray& r) { return w.trace(t.wide_view(), r); }));
    fn(name + " counted", each_ray([&](const Ray& r) {
         TraversalStats s;
         return w.trace_counted(t.wide_view(), r, s);
       }));
  }
  for (const PacketTraversal& k : packet_traversals()) {
    if (!k.supported()) continue;
    const std::string name = t.name + " " + std::string(k.name);
    fn(name, in_packets([&](const RayPacket& p, PacketHits& h) { k.trace(t.view(), p, h); }));
    fn(name + " counted", in_packets([&](const RayPacket& p, PacketHits& h) {
         PacketStats s;
         k.trace_counted(t.view(), p, h, s);
       }));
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

/* Every builder's trees by every traversal, exact on every pixel of the small camera: no
   allowance for ill-conditioning, as the homework tree's test; `also(what, hits)` checks more. */
template <class Also = void (*)(const std::string&, const std::vector<Hit>&)>
void expect_every_pixel_matches(
    std::span<const Sphere> spheres,
    Also also = [](const std::string&, const std::vector<Hit>&) {}) {
  const Camera camera = test::small_camera();
  const std::vector<Ray> rays = test::camera_rays(camera);
  const std::vector<test::Reference> refs = test::references(spheres, rays);
  int ill = 0;
  for (const Trees& t : all_trees(spheres)) {
    for_each_traversal(t, [&](const std::string& what, auto trace) {
      const std::vector<Hit> hits = trace(rays);
      EXPECT_EQ(mismatches(spheres, rays, hits, refs, false, what, ill), 0) << what;
      also(what, hits);
    });
  }
}

TEST_P(BvhTraversal, EveryPixelMatchesBruteForce) {
  expect_every_pixel_matches(make_uniform_scene(GetParam()).spheres);
}

TEST_P(BvhTraversal, StressRaysMatchBruteForce) {
  const Scene scene = make_uniform_scene(GetParam());
  const std::span<const Sphere> spheres = scene.spheres;
  const std::vector<Ray> rays = test::hard_rays(spheres, GetParam());
  const std::vector<test::Reference> refs = test::references(spheres, rays);
  int ill = 0, total = 0;
  for (const Trees& t : all_trees(spheres)) {
    for_each_traversal(t, [&](const std::string& what, auto trace) {
      EXPECT_EQ(mismatches(spheres, rays, trace(rays), refs, true, what, ill), 0) << what;
      total += int(rays.size());
    });
  }
  EXPECT_LE(ill, total / 1000) << "too many rays excused as ill-conditioned";
}

class BvhTraversalFamily : public testing::TestWithParam<std::string> {};

INSTANTIATE_TEST_SUITE_P(Families, BvhTraversalFamily,
                         testing::Values("uniform", "clustered", "mixed_radii", "ground"));

/* Every builder and every binary, 8-wide and packet traversal on every scene family. */
TEST_P(BvhTraversalFamily, EveryPixelMatchesBruteForce) {
  expect_every_pixel_matches(make_scene(*find_scene_family(GetParam()), 1025).spheres);
}

/* Tiles of 4x4 pixels, with partial tiles at the edges (98 = 24 * 4 + 2), give the single-ray
   frame for any thread count, and the counted frame gives it too with each ray's own work. */
TEST(PacketFrames, TilesGiveTheSingleRayFrame) {
  const Scene scene = make_uniform_scene(20000);
  Camera camera;
  camera.width = 98;
  camera.height = 61;
  const Trees t = std::move(all_trees(scene.spheres).front());
  const Frame single =
      trace_frame_with(camera, [&](const Ray& r) { return trace_bvh_fast(t.view(), r); });
  for (const PacketTraversal& k : packet_traversals()) {
    if (!k.supported()) continue;
    for (int threads : {1, 2, 3}) {
      const Frame frame = trace_frame_packets(t.view(), camera, k, threads);
      ASSERT_EQ(frame.hits.size(), single.hits.size());
      for (std::size_t i = 0; i < single.hits.size(); ++i) {
        ASSERT_EQ(frame.hits[i].prim, single.hits[i].prim) << k.name << " pixel " << i;
        ASSERT_EQ(frame.hits[i].t, single.hits[i].t) << k.name << " pixel " << i;
      }
    }
    FrameCost cost;
    const Frame counted = trace_frame_packets_counted(t.view(), camera, k, cost, 2);
    for (std::size_t i = 0; i < single.hits.size(); ++i) {
      ASSERT_EQ(counted.hits[i].prim, single.hits[i].prim) << k.name << " pixel " << i;
      // Every ray tests the root's box; a hit ray has also tested its sphere.
      ASSERT_GE(cost.box_tests[i], 1u) << k.name << " pixel " << i;
    }
    EXPECT_GE(cost.total.sphere_tests, hit_pixels(single.hits)) << k.name;
    EXPECT_EQ(cost.box_tests.size(), single.hits.size());
  }
}

// Each sphere twice, at i and i + n: every hit is an exact tie, which goes to the lower index.
TEST(BvhTraversal, DuplicateSpheresTieToTheLowerIndex) {
  const Scene base = make_uniform_scene(500);
  std::vector<Sphere> spheres(base.spheres.begin(), base.spheres.end());
  spheres.insert(spheres.end(), base.spheres.begin(), base.spheres.end());
  expect_every_pixel_matches(spheres, [](const std::string& what, const std::vector<Hit>& hits) {
    for (const Hit& h : hits) ASSERT_TRUE(h.prim == kNoHit || h.prim < 500) << what;
  });
}

TEST(BvhTraversal, EmptyTreeMisses) {
  const Ray ray{{0, 0, 0}, {0, 0, 1}};
  EXPECT_EQ(trace_bvh_fast({}, ray).prim, kNoHit);
  for (const WideTraversal& w : wide_traversals()) {
    if (w.supported()) {
      EXPECT_EQ(w.trace({}, ray).prim, kNoHit) << w.name;
    }
  }
  const Ray one[] = {ray};
  const RayPacket packet(one, ~LaneMask{0});
  EXPECT_EQ(packet.valid, 1u);
  for (const PacketTraversal& k : packet_traversals()) {
    if (!k.supported()) continue;
    PacketHits hits(packet);
    k.trace({}, packet, hits);
    EXPECT_EQ(hits[0].prim, kNoHit) << k.name;
  }
}

TEST(BvhTraversal, WideRegistryHasAScalarFallback) {
  ASSERT_NE(find_wide_traversal("wide8_scalar"), nullptr);
  EXPECT_TRUE(find_wide_traversal("wide8_scalar")->supported());
  EXPECT_TRUE(fastest_wide_traversal().supported());
  EXPECT_EQ(find_wide_traversal("wide4"), nullptr);
  ASSERT_NE(find_packet_traversal("packet16_scalar"), nullptr);
  EXPECT_TRUE(find_packet_traversal("packet16_scalar")->supported());
  EXPECT_TRUE(fastest_packet_traversal().supported());
  EXPECT_EQ(find_packet_traversal("packet8"), nullptr);
}

}  // namespace
}  // namespace bvhlab
