#include "bvhlab/trace/diffuse.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "bvhlab/scene/scene.h"
#include "bvhlab/scene/scene_family.h"
#include "bvhlab/testing/testing.h"
#include "bvhlab/testing/trees.h"
#include "bvhlab/trace/trace.h"

namespace bvhlab {
namespace {

constexpr uint64_t kFirstRaysHash = 17429899692929535638ull;

TEST(DiffuseRays, DirectionsAreUnitAndAboveTheSurfaceForAnyNormal) {
  SplitMix64 rng(5);
  // The poles, where the basis turns (n.z = -1 is its delicate case), and near them.
  std::vector<Vec3> normals = {{0, 0, 1},
                               {0, 0, -1},
                               {1, 0, 0},
                               {0, -1, 0},
                               normalize({1e-4f, 0, -1}),
                               normalize({0, 1e-3f, 1})};
  for (int i = 0; i < 200; ++i) normals.push_back(test::random_direction(rng));
  for (const Vec3 n : normals) {
    for (int k = 0; k < 200; ++k) {
      const float u1 = rng.next_float(), u2 = rng.next_float();
      const Vec3 d = cosine_direction(n, u1, u2);
      ASSERT_NEAR(std::sqrt(dot(d, d)), 1.0f, 1e-5f) << n.x << "," << n.y << "," << n.z;
      // cos(theta) = sqrt(1 - u2): the basis keeps it, up to rounding.
      ASSERT_NEAR(dot(d, n), std::sqrt(1.0f - u2), 2e-6f);
    }
  }
}

TEST(DiffuseRays, CosineWeighted) {
  // For p(w) = cos(theta) / pi over the hemisphere, E[cos theta] = 2/3 and E[cos^2] = 1/2.
  SplitMix64 rng(kDiffuseSeed);
  const Vec3 n = normalize({0.3f, -0.5f, 0.8f});
  double cos_sum = 0, cos2_sum = 0;
  constexpr int kSamples = 200000;
  for (int i = 0; i < kSamples; ++i) {
    const float u1 = rng.next_float(), u2 = rng.next_float();
    const double c = dot(cosine_direction(n, u1, u2), n);
    cos_sum += c, cos2_sum += c * c;
  }
  EXPECT_NEAR(cos_sum / kSamples, 2.0 / 3.0, 3e-3);
  EXPECT_NEAR(cos2_sum / kSamples, 0.5, 3e-3);
}

struct Image {
  Scene scene;
  test::EveryTree trees;
  Camera camera;
  Frame primary;
  explicit Image(uint64_t n, std::string_view family = "uniform")
      : scene(make_scene(*find_scene_family(family), n)),
        trees(scene.spheres),
        primary(trace_frame(trees.view(TreeKind::bvh), camera, fastest_traversal(TreeKind::bvh))) {}
};

TEST(DiffuseRays, SppRaysFromEachHitPixelInRowMajorOrderJustOutsideItsSphere) {
  const Image im(1000);
  const std::vector<Ray> rays = diffuse_rays(im.trees.bvh_spheres, im.camera, im.primary.hits, 3);
  ASSERT_EQ(rays.size(), 3 * hit_pixels(im.primary.hits));
  std::size_t k = 0;
  for (std::size_t pixel = 0; pixel < im.primary.hits.size(); ++pixel) {
    const Hit& h = im.primary.hits[pixel];
    if (h.prim == kNoHit) continue;
    const Sphere& s = im.scene.spheres[h.prim];
    for (int j = 0; j < 3; ++j, ++k) {
      const Ray& r = rays[k];
      ASSERT_EQ(r.origin.x, rays[k - std::size_t(j)].origin.x);  // one origin a pixel
      const Vec3 d = r.origin - s.center;
      ASSERT_GT(std::sqrt(dot(d, d)), s.radius) << "ray " << k << " starts inside its sphere";
      ASSERT_GE(dot(r.dir, d), 0.0f) << "ray " << k << " points into its sphere";
      ASSERT_EQ(r.tmin, 0.0f);
      ASSERT_EQ(r.tmax, std::numeric_limits<float>::infinity());
    }
  }
  EXPECT_THROW(diffuse_rays(im.trees.bvh_spheres, im.camera, im.primary.hits, 0),
               std::invalid_argument);
}

TEST(DiffuseRays, ARowSampleIsTheWholeImagesRaysOfThoseRows) {
  const Image im(1000);
  const int spp = 3, stride = 5;
  const std::vector<Ray> all = diffuse_rays(im.trees.bvh_spheres, im.camera, im.primary.hits, spp);
  std::vector<Ray> want;
  std::size_t k = 0;
  for (std::size_t pixel = 0; pixel < im.primary.hits.size(); ++pixel) {
    if (im.primary.hits[pixel].prim == kNoHit) continue;
    const bool kept = (pixel / std::size_t(im.camera.width)) % stride == 0;
    for (int j = 0; j < spp; ++j, ++k)
      if (kept) want.push_back(all[k]);
  }
  const std::vector<Ray> got =
      diffuse_rays(im.trees.bvh_spheres, im.camera, im.primary.hits, spp, stride);
  ASSERT_EQ(got.size(), want.size());
  ASSERT_GT(got.size(), 0u);
  ASSERT_LT(got.size(), all.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(std::memcmp(&got[i], &want[i], sizeof(Ray)), 0) << "ray " << i;
  }
  EXPECT_THROW(diffuse_rays(im.trees.bvh_spheres, im.camera, im.primary.hits, spp, 0),
               std::invalid_argument);
}

TEST(DiffuseRays, TheOffsetIsAThousandthOfTheRadiusButAtLeastAFewFloatSpacings) {
  for (const uint64_t n : {1000ull, 1000000ull, 1000000000ull}) {
    const float r = uniform_radius(n);
    EXPECT_EQ(origin_offset({{0.99f, 0.5f, 0.999f}, r}, r), 1e-3f * r) << n;
  }
  const float r = uniform_radius(1000000);
  EXPECT_EQ(origin_offset({{0.5f, 0.5f, 0.5f}, 8 * r}, r), 1e-3f * r);
  const float ground = origin_offset({{0.5f, -1000.0f, 0.5f}, 1000.0f}, r);
  EXPECT_EQ(ground, std::ldexp(2000.0f, -22));
  // The sphere test's c = |o - c|^2 - r^2, about 2 r e from there, stands clear of r^2's spacing.
  EXPECT_GT(2 * 1000.0f * ground, 4 * std::ldexp(1e6f, -23));
}

TEST(DiffuseRays, NoRayHitsTheSphereItLeavesNotEvenTheGround) {
  for (const std::string_view family : {"uniform", "ground", "mixed_radii"}) {
    const Image im(1000, family);
    const std::vector<Ray> rays = diffuse_rays(im.trees.bvh_spheres, im.camera, im.primary.hits, 4);
    std::size_t k = 0, from_ground = 0;
    for (const Hit& h : im.primary.hits) {
      if (h.prim == kNoHit) continue;
      from_ground += h.prim == 0 ? 4 : 0;
      for (int j = 0; j < 4; ++j, ++k) {
        ASSERT_EQ(intersect(im.scene.spheres[h.prim], rays[k], rays[k].tmax),
                  std::numeric_limits<float>::infinity())
            << family << " ray " << k << " hits the sphere it leaves, " << h.prim;
      }
    }
    if (family == "ground") {
      EXPECT_GT(from_ground, 100000u);
    }
  }
}

TEST(DiffuseRays, FastestTraversalsAreTheFloatBruteForceBitForBit) {
  for (const std::string_view family : {"uniform", "ground"}) {
    const Image im(300, family);
    const std::vector<Ray> all = diffuse_rays(im.trees.bvh_spheres, im.camera, im.primary.hits, 1);
    std::vector<Ray> rays;
    for (std::size_t i = 0; i < all.size(); i += 13) rays.push_back(all[i]);
    const std::vector<test::Reference> refs = test::references(im.scene.spheres, rays);
    for (const TreeKind kind : {TreeKind::homework, TreeKind::bvh, TreeKind::wide_bvh}) {
      const Traversal& t = fastest_traversal(kind);
      for (const Query q : kQueries) {
        const std::vector<Hit> hits = test::trace_all(t, im.trees.view(kind), rays, q);
        for (std::size_t i = 0; i < rays.size(); ++i) {
          if (q == Query::closest) {
            ASSERT_EQ(hits[i].prim, refs[i].fb.prim) << family << " " << t.name << " ray " << i;
            ASSERT_EQ(hits[i].t, refs[i].fb.t) << family << " " << t.name << " ray " << i;
          } else {
            ASSERT_EQ(hits[i].prim != kNoHit, refs[i].fb.prim != kNoHit) << t.name << " ray " << i;
          }
        }
      }
    }
  }
}

/* FNV-1a over the bits of every field of `rays`. */
uint64_t bits_hash(std::span<const Ray> rays) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (const Ray& r : rays)
    for (const float f :
         {r.origin.x, r.origin.y, r.origin.z, r.dir.x, r.dir.y, r.dir.z, r.tmin, r.tmax})
      for (int byte = 0; byte < 4; ++byte)
        h = (h ^ ((std::bit_cast<uint32_t>(f) >> (8 * byte)) & 0xff)) * 0x100000001b3ull;
  return h;
}

// The first thousand rays at N = 1000, K = 4, bit for bit as this implementation makes them (an
// independent implementation of the same steps agreed with it on every bit of 10,608 rays from
// random spheres and hits): a last bit changed anywhere in the steps, by an operation reordered
// or contracted, changes the hash.
TEST(DiffuseRays, TheFirstRaysBitForBit) {
  const Image im(1000);
  const std::vector<Ray> rays = diffuse_rays(im.trees.bvh_spheres, im.camera, im.primary.hits, 4);
  ASSERT_GE(rays.size(), 1000u);
  EXPECT_EQ(bits_hash(std::span(rays).first(1000)), kFirstRaysHash);
}

// An independent implementation of these rays, from Embree's primary hits and, we take it, with
// Embree's own sphere test for the diffuse rays, K = 4: rays, closest hits, sum of (hit id + 1).
struct Expected {
  uint64_t n, rays, hits, checksum;
};
constexpr Expected kIndependent[] = {{10, 191988, 16366, 101812},
                                     {100, 325444, 69558, 3183497},
                                     {1000, 536948, 207470, 102641460},
                                     {10000, 689328, 361826, 1813352620}};

std::vector<Hit> diffuse_hits(const Image& im, std::span<const Sphere> leaf_spheres,
                              std::span<const Hit> primary) {
  const std::vector<Ray> rays = diffuse_rays(leaf_spheres, im.camera, primary, 4);
  return test::trace_all(fastest_traversal(TreeKind::bvh), im.trees.view(TreeKind::bvh), rays);
}

/* The same rays, but for a few: a ray whose primary t differs in its last bit, or that grazes a
   sphere that one sphere test hits and the other misses, changes the hits by one and the sum by
   at most N. Our sphere test is the float brute force's (the test above). */
void expect_close(std::span<const Hit> hits, const Expected& e, uint64_t rays_differing) {
  const auto diff = [](uint64_t a, uint64_t b) { return a > b ? a - b : b - a; };
  EXPECT_EQ(hits.size(), e.rays) << "N = " << e.n;
  EXPECT_LE(diff(hit_pixels(hits), e.hits), rays_differing) << "N = " << e.n;
  EXPECT_LE(diff(checksum(hits), e.checksum), rays_differing * e.n) << "N = " << e.n;
}

TEST(DiffuseRays, MatchAnIndependentImplementationButForAFewRays) {
  for (const Expected& e : kIndependent) {
    const Image im(e.n);
    expect_close(diffuse_hits(im, im.trees.bvh_spheres, im.primary.hits), e,
                 4);  // one ray differs, measured
  }
}

#if BVHLAB_WITH_EMBREE
TEST(DiffuseRays, FromEmbreesPrimaryHitsTheyAreTheIndependentOnesExactlyAtSmallN) {
  for (const Expected& e : kIndependent) {
    const Image im(e.n);
    Frame embree = trace_frame(im.trees.view(TreeKind::embree), im.camera,
                               fastest_traversal(TreeKind::embree));
    for (Hit& h : embree.hits) h.leaf = h.prim;  // Embree's spheres are the scene's
    const std::vector<Hit> hits = diffuse_hits(im, im.scene.spheres, embree.hits);
    if (e.n <= 100) {
      EXPECT_EQ(hit_pixels(hits), e.hits) << "N = " << e.n;
      EXPECT_EQ(checksum(hits), e.checksum) << "N = " << e.n;
    }
    expect_close(hits, e, 4);  // two rays differ at N = 10^4, measured
  }
}
#endif

}  // namespace
}  // namespace bvhlab
