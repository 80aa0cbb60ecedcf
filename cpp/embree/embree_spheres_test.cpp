#include "embree/embree_spheres.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bvhlab/geom/reference.h"
#include "bvhlab/geom/rng.h"
#include "bvhlab/homework/build.h"
#include "bvhlab/scene/scene.h"
#include "bvhlab/testing/testing.h"
#include "bvhlab/trace/batch.h"
#include "bvhlab/trace/trace.h"
#include "bvhlab/trace/traversals.h"
#include "embree/stdout_capture.h"

namespace bvhlab::embree {
namespace {

/* The uniform scene with bvhlab's homework tree over it, the tree every image is checked by. */
struct HomeworkScene {
  std::vector<Sphere> spheres;
  CompleteTree tree;
  Buffer<Sphere> leaf_spheres;

  explicit HomeworkScene(uint32_t n) {
    const Scene scene = make_uniform_scene(n);
    spheres.assign(scene.spheres.begin(), scene.spheres.end());
    tree = build_tree(*find_builder("homework"), test::sphere_boxes(spheres));
    leaf_spheres = spheres_in_leaf_order(tree.nodes, spheres);
  }
  SceneView view() const { return {tree.nodes, leaf_spheres}; }
};

/* The primary image of `embree` by one of the registry's Embree lines. */
Frame frame_by(std::string_view line, const EmbreeSpheres& embree, const Camera& camera) {
  return bvhlab::trace_frame(TreeView(&embree), camera, *find_traversal(line));
}
Frame single_ray_frame(const EmbreeSpheres& embree, const Camera& camera) {
  return frame_by("rtcIntersect1", embree, camera);
}
Frame packet_frame(const EmbreeSpheres& embree, const Camera& camera) {
  return frame_by("rtcIntersect16", embree, camera);
}

bool t_close(double got, double want) {
  return std::abs(got - want) <= 1e-4 * std::abs(want);
}

std::string describe(const Ray& ray) {
  std::ostringstream s;
  s << "origin (" << ray.origin.x << ", " << ray.origin.y << ", " << ray.origin.z << ") dir ("
    << ray.dir.x << ", " << ray.dir.y << ", " << ray.dir.z << ") tmax " << ray.tmax;
  return s.str();
}

class EmbreeVsBvhlab : public testing::TestWithParam<uint32_t> {};
INSTANTIATE_TEST_SUITE_P(SceneSizes, EmbreeVsBvhlab, testing::Values(1, 10, 100, 1000, 10000));

// Exact: the same sphere at every pixel as bvhlab's homework tree and as double-precision brute
// force, by single rays and by packets; t within 1e-4 relative of the double answer.
TEST_P(EmbreeVsBvhlab, EveryPixelHasTheSameSphere) {
  const HomeworkScene s(GetParam());
  const EmbreeSpheres embree(s.spheres);
  const Camera camera = test::small_camera();
  const Frame ours = bvhlab::trace_frame(s.view(), camera, test::recursive());
  const Frame single = single_ray_frame(embree, camera);
  const Frame packets = packet_frame(embree, camera);
  ASSERT_EQ(single.hits.size(), ours.hits.size());
  ASSERT_EQ(packets.hits.size(), ours.hits.size());
  int failures = 0;
  for (std::size_t i = 0; i < ours.hits.size() && failures < 5; ++i) {
    const Ray ray = camera.primary_ray(int(i % camera.width), int(i / camera.width));
    const RefHit ref = brute_force_double(s.spheres, ray);
    const Hit& a = single.hits[i];
    const Hit& b = packets.hits[i];
    const bool ok = a.prim == ours.hits[i].prim && a.prim == ref.prim && b.prim == a.prim &&
                    (a.prim == kNoHit || (t_close(a.t, ref.t) && t_close(b.t, ref.t)));
    if (!ok) {
      ++failures;
      ADD_FAILURE() << "pixel " << i << ": rtcIntersect1 " << a.prim << " (t " << a.t
                    << "), rtcIntersect16 " << b.prim << " (t " << b.t << "), bvhlab "
                    << ours.hits[i].prim << ", double " << ref.prim << " (t " << ref.t << ")";
    }
  }
  EXPECT_GT(hit_pixels(single.hits), 0u);
}

// The README's checksums of the 512x512 image, computed independently in double precision.
TEST(EmbreeSpheres, ReproducesTheKnownChecksums) {
  const std::pair<uint32_t, uint64_t> known[] = {
      {1, 37824}, {10, 275503}, {100, 3728103}, {1000, 65945430}};
  for (const auto& [n, sum] : known) {
    const EmbreeSpheres embree(make_uniform_scene(n).spheres);
    EXPECT_EQ(checksum(single_ray_frame(embree, Camera{}).hits), sum) << "rtcIntersect1, N=" << n;
    EXPECT_EQ(checksum(packet_frame(embree, Camera{}).hits), sum) << "rtcIntersect16, N=" << n;
  }
}

// Sizes that are not multiples of the 4x4 tile: the masked lanes write nothing, and every pixel
// is the single ray's sphere; t may differ in the last bits (the 16-wide kernel rounds otherwise).
TEST(EmbreeSpheres, PacketsEqualSingleRaysAtAnyImageSize) {
  const EmbreeSpheres embree(make_uniform_scene(1000).spheres);
  for (const auto& [w, h] : {std::pair{1, 1}, {3, 5}, {97, 83}, {64, 64}, {6, 2}}) {
    Camera camera;
    camera.width = w;
    camera.height = h;
    const Frame single = single_ray_frame(embree, camera);
    const Frame packets = packet_frame(embree, camera);
    ASSERT_EQ(packets.width, w);
    ASSERT_EQ(packets.height, h);
    ASSERT_EQ(packets.hits.size(), std::size_t(w) * h);
    for (std::size_t i = 0; i < single.hits.size(); ++i) {
      ASSERT_EQ(packets.hits[i].prim, single.hits[i].prim) << w << "x" << h << " pixel " << i;
      if (single.hits[i].prim != kNoHit) {
        ASSERT_NEAR(packets.hits[i].t, single.hits[i].t, 1e-6 * single.hits[i].t)
            << w << "x" << h << " pixel " << i;
      }
      ASSERT_EQ(single.hits[i].prim, embree.trace(camera.primary_ray(int(i % w), int(i / w))).prim);
    }
  }
}

/* Random rays from outside the cube and from inside it, some from within a sphere, some with a
   short tmax. */
std::vector<Ray> random_rays(std::span<const Sphere> spheres, uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<Ray> rays;
  for (int i = 0; i < 600; ++i) {
    rays.push_back({test::uniform_point(rng, -1, 2), test::random_direction(rng)});
    rays.push_back({test::uniform_point(rng, 0, 1), test::random_direction(rng)});
    if (i % 10 == 0) rays.back().tmax = test::uniform(rng, 0, 2);
    const Sphere& s = spheres[rng.next() % spheres.size()];
    const Vec3 offset = test::uniform_point(rng, -0.5f * s.radius, 0.5f * s.radius);
    rays.push_back({s.center + offset, test::random_direction(rng)});
  }
  return rays;
}

std::vector<Sphere> uniform_spheres(uint32_t n) {
  const Scene scene = make_uniform_scene(n);
  return std::vector<Sphere>(scene.spheres.begin(), scene.spheres.end());
}

/* Whether Embree's `got` is double-precision brute force's sphere for `ray`, at its t; a
   different sphere is excused (and counted in `ill`) where the ray grazes one or meets two at
   equal t to within float precision (reference.h's ill_conditioned). */
bool agrees(std::span<const Sphere> spheres, const Ray& ray, const Hit& got, int& ill) {
  const RefHit ref = brute_force_double(spheres, ray);
  if (got.prim == ref.prim && (got.prim == kNoHit || t_close(got.t, ref.t))) return true;
  if (got.prim != ref.prim && ill_conditioned(spheres, ray, got.prim, ref.prim)) {
    ++ill;
    return true;
  }
  ADD_FAILURE() << "N=" << spheres.size() << ": Embree " << got.prim << " (t " << got.t
                << "), double " << ref.prim << " (t " << ref.t << ") " << describe(ray);
  return false;
}

// Agreement with double-precision brute force, except rays that graze a sphere or meet two at
// equal t to within float precision, which must be rare.
TEST(EmbreeSpheres, RandomRaysAgreeWithBruteForce) {
  int ill = 0, total = 0;
  for (const uint32_t n : {1u, 100u, 1000u, 10000u}) {
    const std::vector<Sphere> spheres = uniform_spheres(n);
    const EmbreeSpheres embree(spheres);
    for (const Ray& ray : random_rays(spheres, n)) {
      ++total;
      agrees(spheres, ray, embree.trace(ray), ill);
    }
  }
  EXPECT_LE(ill, total / 1000) << "too many rays excused as ill-conditioned";
  if (ill > 0) std::printf("%d of %d rays ill-conditioned\n", ill, total);
}

// A batch of incoherent rays (random origins and directions, not the image's tiles) under either
// ray-query hint, by single rays and by packets: the hint changes no answer of either query, to
// the bit, and the nearest hits agree with double-precision brute force as above.
TEST(EmbreeSpheres, IncoherentBatchesAgreeWithBruteForceUnderEitherHint) {
  using Batch =
      void (EmbreeSpheres::*)(std::span<const Ray>, Query, std::span<Hit>, int, Coherence) const;
  const std::pair<const char*, Batch> kernels[] = {{"rtcIntersect1", &EmbreeSpheres::trace1},
                                                   {"rtcIntersect16", &EmbreeSpheres::trace16}};
  int ill = 0, total = 0;
  for (const uint32_t n : {10u, 1000u, 10000u}) {
    const std::vector<Sphere> spheres = uniform_spheres(n);
    const EmbreeSpheres embree(spheres);
    const std::vector<Ray> rays = random_rays(spheres, n + 7);
    for (const auto& [name, batch] : kernels) {
      for (const Query q : kQueries) {
        std::vector<Hit> incoherent(rays.size()), coherent(rays.size());
        (embree.*batch)(rays, q, incoherent, 1, Coherence::incoherent);
        (embree.*batch)(rays, q, coherent, 1, Coherence::coherent);
        for (std::size_t i = 0; i < rays.size(); ++i)
          ASSERT_TRUE(coherent[i].prim == incoherent[i].prim && coherent[i].t == incoherent[i].t)
              << name << " " << kQueryNames[int(q)] << " N=" << n << " ray " << i << ": coherent "
              << coherent[i].prim << " (t " << coherent[i].t << "), incoherent "
              << incoherent[i].prim << " (t " << incoherent[i].t << ")";
        if (q != Query::closest) continue;
        int failures = 0;
        for (std::size_t i = 0; i < rays.size() && failures < 5; ++i) {
          ++total;
          if (!agrees(spheres, rays[i], incoherent[i], ill)) ++failures;
        }
      }
    }
  }
  EXPECT_LE(ill, total / 1000) << "too many rays excused as ill-conditioned";
}

// The image is Embree's own batch (coherent, checked once); every other line is handed it a
// piece at a time. (traversals_test's FrameIsEveryPixelsRay checks the image pixel by pixel.)
TEST(EmbreeSpheres, OnlyEmbreesLinesTraceTheImageTheirOwnWay) {
  for (const Traversal& t : traversals())
    EXPECT_EQ(t.trace_image != nullptr, t.tree == TreeKind::embree) << t.name;
}

TEST(EmbreeSpheres, EmptySceneMisses) {
  const EmbreeSpheres embree(std::span<const Sphere>{});
  EXPECT_EQ(embree.trace(Camera{}.primary_ray(256, 256)).prim, kNoHit);
  Camera camera = test::small_camera();
  EXPECT_EQ(hit_pixels(packet_frame(embree, camera).hits), 0u);
}

TEST(EmbreeSpheres, MovedSceneStillTraces) {
  const Scene scene = make_uniform_scene(100);
  EmbreeSpheres a(scene.spheres);
  const uint64_t want = checksum(single_ray_frame(a, test::small_camera()).hits);
  EmbreeSpheres b(std::move(a));
  EXPECT_EQ(checksum(single_ray_frame(b, test::small_camera()).hits), want);
  EmbreeSpheres c(make_uniform_scene(1).spheres);
  c = std::move(b);
  EXPECT_EQ(checksum(packet_frame(c, test::small_camera()).hits), want);
  EXPECT_EQ(c.size(), 100u);
}

// Embree's statistics are read from its verbose output, which never reaches our stdout.
TEST(EmbreeSpheres, VerboseBuildReportsTreeStatisticsSilently) {
  const Scene scene = make_uniform_scene(1000);
  std::optional<TreeStats> stats;
  const std::string printed = capture_stdout([&] {
    Config config;
    config.verbose = true;
    stats = EmbreeSpheres(scene.spheres, config).stats();
  });
  EXPECT_EQ(printed, "");
  ASSERT_TRUE(stats.has_value());
  EXPECT_EQ(stats->primitives, 1000u);
  EXPECT_GT(stats->sah, stats->leaf_sah);
  EXPECT_GT(stats->leaf_sah, 0.0);
  EXPECT_GT(stats->depth, 0u);
  EXPECT_GT(stats->nodes, stats->leaves);
  EXPECT_FALSE(EmbreeSpheres(scene.spheres).stats().has_value());
}

// Embree 3.13.5 builds spheres with one builder whatever the quality (embree_device.h says so).
TEST(EmbreeSpheres, EveryQualityBuildsTheSameTree) {
  const Scene scene = make_uniform_scene(1000);
  Config config;
  config.verbose = true;
  const Device device(config);
  const auto medium = EmbreeSpheres(device, scene.spheres, Quality::medium).stats();
  ASSERT_TRUE(medium.has_value());
  for (const Quality q : {Quality::low, Quality::high}) {
    const auto other = EmbreeSpheres(device, scene.spheres, q).stats();
    ASSERT_TRUE(other.has_value());
    EXPECT_EQ(other->sah, medium->sah) << quality_name(q);
    EXPECT_EQ(other->nodes, medium->nodes) << quality_name(q);
  }
}

}  // namespace
}  // namespace bvhlab::embree
