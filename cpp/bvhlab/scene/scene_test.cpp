#include "bvhlab/scene/scene.h"

#include <gtest/gtest.h>

#include "bvhlab/geom/rng.h"
#include "bvhlab/homework/build.h"
#include "bvhlab/trace/trace.h"

namespace bvhlab {
namespace {

TEST(Scene, RadiusFollowsTheCubeRootRule) {
  EXPECT_FLOAT_EQ(uniform_radius(1), 0.25f);
  EXPECT_FLOAT_EQ(uniform_radius(1000), 0.025f);
  EXPECT_FLOAT_EQ(uniform_radius(1000000), 0.0025f);
}

TEST(Scene, FirstSphereComesFromSplitMix64) {
  // splitmix64(12345): the top 24 bits of its first three outputs, worked out by hand.
  const Scene scene = make_uniform_scene(3);
  EXPECT_EQ(scene.spheres[0].center.x, 2232706 * 0x1p-24f);
  EXPECT_EQ(scene.spheres[0].center.y, 3436252 * 0x1p-24f);
  EXPECT_EQ(scene.spheres[0].center.z, 2005591 * 0x1p-24f);
  EXPECT_EQ(scene.spheres.size(), 3u);
  EXPECT_EQ(scene.spheres[2].radius, uniform_radius(3));
}

TEST(Scene, AnySphereCanBeMadeAlone) {
  // Against the generator run in sequence, as the scene's definition says.
  SplitMix64 rng(777);
  for (uint64_t i = 0; i < 1000; ++i) {
    const Sphere s = uniform_sphere(0.5f, 777, i);
    EXPECT_EQ(s.center.x, rng.next_float());
    EXPECT_EQ(s.center.y, rng.next_float());
    EXPECT_EQ(s.center.z, rng.next_float());
    EXPECT_EQ(s.radius, 0.5f);
  }
  const Scene scene = make_uniform_scene(1000, 777);
  for (uint64_t i : {0u, 1u, 2u, 500u, 999u}) {
    const Sphere s = uniform_sphere(uniform_radius(1000), 777, i);
    EXPECT_EQ(s.center.x, scene.spheres[i].center.x);
    EXPECT_EQ(s.center.y, scene.spheres[i].center.y);
    EXPECT_EQ(s.center.z, scene.spheres[i].center.z);
    EXPECT_EQ(s.radius, scene.spheres[i].radius);
  }
}

struct KnownAnswer {
  uint64_t n, checksum, hit_pixels;
};

class KnownAnswers : public testing::TestWithParam<KnownAnswer> {};

// Computed independently in double precision, 512x512, seed 12345.
INSTANTIATE_TEST_SUITE_P(DoublePrecisionReference, KnownAnswers,
                         testing::Values(KnownAnswer{1, 37824, 37824},
                                         KnownAnswer{10, 275503, 47997},
                                         KnownAnswer{100, 3728103, 81361},
                                         KnownAnswer{1000, 65945430, 134237}));

TEST_P(KnownAnswers, HomeworkTreeReproducesTheImage) {
  const Scene scene = make_uniform_scene(GetParam().n);
  std::vector<Aabb> boxes;
  for (const Sphere& s : scene.spheres) boxes.push_back(bounds(s));
  const CompleteTree tree = build_tree(*find_builder("homework"), boxes);
  const Buffer<Sphere> leaf_spheres = spheres_in_leaf_order(tree.nodes, scene.spheres);
  const Frame frame =
      trace_frame({tree.nodes, leaf_spheres}, Camera{}, *find_traversal("recursive"));
  EXPECT_EQ(checksum(frame.hits), GetParam().checksum);
  EXPECT_EQ(hit_pixels(frame.hits), GetParam().hit_pixels);
}

}  // namespace
}  // namespace bvhlab
