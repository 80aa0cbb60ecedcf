#include "bvhlab/scene/scene_family.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "bvhlab/homework/build.h"
#include "bvhlab/testing/testing.h"
#include "bvhlab/trace/trace.h"
#include "bvhlab/util/parallel.h"

namespace bvhlab {
namespace {

TEST(SceneFamily, UniformIsTheHomeworksScene) {
  const Scene a = make_scene(*find_scene_family("uniform"), 1000);
  const Scene b = make_uniform_scene(1000);
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  EXPECT_EQ(std::memcmp(a.spheres.data(), b.spheres.data(), sizeof(Sphere) * 1000), 0);
  EXPECT_EQ(find_scene_family("no such scene"), nullptr);
}

class EveryFamily : public testing::TestWithParam<std::string> {
 protected:
  const SceneFamily& family() const { return *find_scene_family(GetParam()); }
};

INSTANTIATE_TEST_SUITE_P(Families, EveryFamily,
                         testing::Values("uniform", "clustered", "mixed_radii", "ground"));

TEST_P(EveryFamily, AnySphereCanBeMadeAloneAndOnAnyThread) {
  const Scene scene = make_scene(family(), 5000, 99);
  const SceneParams p = family().params(5000, 99);
  std::vector<Sphere> again(5000);
  parallel_for(again.size(), 3, [&](std::size_t i) { again[i] = family().sphere(p, i); });
  EXPECT_EQ(std::memcmp(again.data(), scene.spheres.data(), sizeof(Sphere) * 5000), 0);
  for (const Sphere& s : scene.spheres) {
    EXPECT_GT(s.radius, 0.0f);
    EXPECT_TRUE(std::isfinite(s.center.x) && std::isfinite(s.center.y) &&
                std::isfinite(s.center.z));
  }
  EXPECT_NE(std::memcmp(make_scene(family(), 5000, 100).spheres.data(), scene.spheres.data(),
                        sizeof(Sphere) * 5000),
            0)
      << "another seed, another scene";
}

/* Every builder, traversal and box test against double-precision brute force, on every pixel. */
TEST_P(EveryFamily, EveryTraversalMatchesBruteForce) {
  const Scene scene = make_scene(family(), 1025);
  const test::TestScene ts(scene.spheres);
  const Camera camera = test::small_camera();
  const std::vector<Ray> rays = test::camera_rays(camera);
  const std::vector<test::Reference> refs = test::references(scene.spheres, rays);
  for (std::size_t b = 0; b < builders().size(); ++b) {
    for (std::string_view name : traversal_names()) {
      for (std::string_view slab : slab_names()) {
        const Frame frame = trace_frame(ts.view(b), camera, *find_traversal(name, slab));
        int wrong = 0;
        for (std::size_t i = 0; i < rays.size(); ++i) {
          wrong += frame.hits[i].prim != refs[i].fb.prim || frame.hits[i].t != refs[i].fb.t;
          wrong += frame.hits[i].prim != refs[i].db.prim;
        }
        EXPECT_EQ(wrong, 0) << builders()[b].name << " " << name << " " << slab;
      }
    }
  }
}

TEST(ParallelBuild, AnyThreadCountBuildsTheSameTree) {
  const std::vector<Aabb> boxes = test::sphere_boxes(make_uniform_scene(100000).spheres);
  for (const BuilderInfo& b : builders()) {
    const CompleteTree one = build_tree(b, boxes, {kDefaultCutoff, 1});
    for (int threads : {2, 3, 8}) {
      const CompleteTree many = build_tree(b, boxes, {kDefaultCutoff, threads});
      EXPECT_EQ(std::memcmp(one.nodes.data(), many.nodes.data(), one.bytes()), 0)
          << b.name << " with " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace bvhlab
