#pragma once
// Test-only helpers: scenes with a tree from every builder, random rays from SplitMix64, and
// brute-force nearest hits, in the library's float and in an independent double-precision
// reference.

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "build.h"
#include "camera.h"
#include "hit.h"
#include "reference.h"
#include "ray.h"
#include "rng.h"
#include "scene.h"
#include "sphere.h"
#include "traverse.h"

namespace bvhlab::test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline std::vector<Aabb> sphere_boxes(std::span<const Sphere> spheres) {
  std::vector<Aabb> boxes;
  for (const Sphere& s : spheres) boxes.push_back(bounds(s));
  return boxes;
}

/* Spheres (hits name indices into these) with one tree per builder, in builders() order, and
   each tree's spheres in its leaf order, as a traversal reads them. */
struct TestScene {
  std::vector<Sphere> spheres;
  std::vector<Aabb> boxes;
  std::vector<CompleteTree> trees;
  std::vector<std::vector<Sphere>> leaf_spheres;

  explicit TestScene(std::span<const Sphere> s)
      : spheres(s.begin(), s.end()), boxes(sphere_boxes(spheres)) {
    for (const BuilderInfo& b : builders()) {
      trees.push_back(build_tree(b, boxes));
      const auto ordered = spheres_in_leaf_order(trees.back().nodes, spheres);
      leaf_spheres.emplace_back(ordered.begin(), ordered.end());
    }
  }
  explicit TestScene(uint32_t n) : TestScene(make_uniform_scene(n).spheres) {}

  SceneView view(std::size_t builder) const {
    return {trees[builder].nodes, leaf_spheres[builder]};
  }
};

inline const Traversal& recursive() {
  return *find_traversal("recursive");
}

/* Small enough for brute force on every pixel, even under the sanitizers. */
inline Camera small_camera() {
  Camera camera;
  camera.width = camera.height = 96;
  return camera;
}

/* A float in [lo, hi). */
inline float uniform(SplitMix64& rng, float lo, float hi) {
  return lo + (hi - lo) * rng.next_float();
}

inline Vec3 uniform_point(SplitMix64& rng, float lo, float hi) {
  const float x = uniform(rng, lo, hi), y = uniform(rng, lo, hi);
  return {x, y, uniform(rng, lo, hi)};
}

/* A unit direction, uniform on the sphere: rejection from the cube, no std:: distributions. */
inline Vec3 random_direction(SplitMix64& rng) {
  for (;;) {
    const Vec3 v = uniform_point(rng, -1.0f, 1.0f);
    const float d2 = dot(v, v);
    if (d2 > 1e-4f && d2 <= 1.0f) return normalize(v);
  }
}

/* A unit vector along `axis` with sign `s`, the other components +0 or -0 at random. */
inline Vec3 axis_direction(SplitMix64& rng, int axis, float s) {
  Vec3 d{0, 0, 0};
  for (int a = 0; a < 3; ++a) d[a] = (rng.next() & 1) != 0 ? -0.0f : 0.0f;
  d[axis] = s;
  return normalize(d);  // keeps the signed zeros
}

/* The nearest hit over every sphere with the library's own float test, ties to the lower index:
   what any traversal must return bit for bit, since culling may not change the answer. */
inline Hit brute_force(std::span<const Sphere> spheres, const Ray& ray) {
  Hit best{ray.tmax, kNoHit};
  for (uint32_t i = 0; i < spheres.size(); ++i) {
    const Hit hit{intersect(spheres[i], ray, best.t), i};
    if (hit.t != std::numeric_limits<float>::infinity() && hit.improves_on(best)) best = hit;
  }
  if (best.prim == kNoHit) best.t = std::numeric_limits<float>::infinity();
  return best;
}

/* Both brute forces' answers for one ray, computed once and checked against every traversal. */
struct Reference {
  Hit fb;     // the library's float test over every sphere
  RefHit db;  // double precision
};

inline std::vector<Reference> references(std::span<const Sphere> spheres,
                                         std::span<const Ray> rays) {
  std::vector<Reference> refs;
  for (const Ray& ray : rays)
    refs.push_back({brute_force(spheres, ray), brute_force_double(spheres, ray)});
  return refs;
}

/* Every pixel's primary ray, row by row from the top, as trace_frame orders its hits. */
inline std::vector<Ray> camera_rays(const Camera& camera) {
  std::vector<Ray> rays;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) rays.push_back(camera.primary_ray(x, y));
  return rays;
}

}  // namespace bvhlab::test
