#pragma once
// Test-only helpers: scenes with a tree from every builder, random rays from SplitMix64, and
// brute-force nearest hits, in the library's float and in an independent double-precision
// reference.

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "bvhlab/geom/camera.h"
#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/geom/reference.h"
#include "bvhlab/geom/rng.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/homework/build.h"
#include "bvhlab/homework/quality.h"
#include "bvhlab/homework/traverse.h"
#include "bvhlab/scene/scene.h"
#include "bvhlab/trace/traversals.h"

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

/* The quality of the homework builder's tree over `spheres`. */
inline TreeQuality quality_of(std::span<const Sphere> spheres) {
  const CompleteTree tree = build_tree(*find_builder("homework"), sphere_boxes(spheres));
  return tree_quality(tree.nodes, spheres_in_leaf_order(tree.nodes, spheres));
}

inline const Traversal& recursive() {
  return *find_traversal("recursive");
}

/* Every ray's answer through one registered traversal, as one batch. */
inline std::vector<Hit> trace_all(const Traversal& t, const TreeView& tree,
                                  std::span<const Ray> rays, Query query = Query::closest,
                                  int threads = 1) {
  std::vector<Hit> hits(rays.size());
  t.trace(tree, rays, query, hits, threads);
  return hits;
}

/* The same through the counting instantiation, each ray's work into `stats`. */
inline std::vector<Hit> trace_all_counted(const Traversal& t, const TreeView& tree,
                                          std::span<const Ray> rays, Query query,
                                          std::vector<TraversalStats>& stats, int threads = 1) {
  std::vector<Hit> hits(rays.size());
  stats.assign(rays.size(), {});
  t.trace_counted(tree, rays, query, hits, stats, threads);
  return hits;
}

/* Every registered line of one tree kind, in registry order. */
inline std::vector<const Traversal*> lines_of(TreeKind kind) {
  std::vector<const Traversal*> out;
  for (const Traversal& t : traversals())
    if (t.tree == kind) out.push_back(&t);
  return out;
}

/* A test name of a registry line: "recursive_williams", "packet16_avx512". */
inline std::string line_name(const Traversal& t) {
  std::string name(t.name);
  if (t.takes_slab) (name += '_') += t.slab;
  return name;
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

/* A ray at a random corner of `box` or, if `edge`, a random point on one of its edges. */
inline Ray aimed_at(SplitMix64& rng, Vec3 origin, const Aabb& box, bool edge) {
  Vec3 target;
  for (int a = 0; a < 3; ++a) target[a] = (rng.next() & 1) != 0 ? box.lo[a] : box.hi[a];
  if (edge) {
    const int a = int(rng.next() % 3);
    target[a] = uniform(rng, box.lo[a], box.hi[a]);
  }
  return {origin, normalize(target - origin)};
}

/* Rays that stress culling: random ones from outside and inside the cube, axis-parallel ones
   through spheres and along their boxes' faces, and ones aimed at spheres' box corners and
   edges. */
inline std::vector<Ray> hard_rays(std::span<const Sphere> spheres, uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<Ray> rays;
  const auto some_sphere = [&] { return spheres[rng.next() % spheres.size()]; };
  for (int i = 0; i < 1000; ++i) {
    rays.push_back({uniform_point(rng, -1, 2), random_direction(rng)});
    rays.push_back({uniform_point(rng, 0, 1), random_direction(rng)});
    if (i % 10 == 0) rays.back().tmax = uniform(rng, 0, 2);
  }
  for (int i = 0; i < 400; ++i) {
    const Sphere sp = some_sphere();
    const Aabb box = bounds(sp);
    const int axis = int(rng.next() % 3);
    const float sign = (rng.next() & 1) != 0 ? 1.0f : -1.0f;
    Vec3 o;
    for (int a = 0; a < 3; ++a) {
      // In a face plane of the sphere's box, through its centre, or anywhere across it.
      const uint64_t where = rng.next() % 4;
      o[a] = where == 0   ? box.lo[a]
             : where == 1 ? box.hi[a]
             : where == 2 ? sp.center[a]
                          : uniform(rng, box.lo[a], box.hi[a]);
    }
    o[axis] = sign > 0 ? -1.0f : 2.0f;
    rays.push_back({o, axis_direction(rng, axis, sign)});
    rays.push_back({uniform_point(rng, 0, 1), axis_direction(rng, axis, sign)});
  }
  for (int i = 0; i < 300; ++i)
    rays.push_back(aimed_at(rng, uniform_point(rng, -1, 2), bounds(some_sphere()), i & 1));
  return rays;
}

}  // namespace bvhlab::test
