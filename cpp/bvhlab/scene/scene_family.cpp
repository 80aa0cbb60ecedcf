#include "bvhlab/scene/scene_family.h"

#include <array>
#include <cmath>

#include "bvhlab/geom/rng.h"
#include "bvhlab/util/registry.h"

namespace bvhlab {

namespace {

/* Streams of their own for what families add to the uniform scene, apart from its centres. */
constexpr uint64_t kClusterSalt = 0xC1D5E7A3B2F40619ull;
constexpr uint64_t kRadiusSalt = 0x5A3C96E1D2B4F087ull;

Sphere uniform(const SceneParams& p, uint64_t i) {
  return uniform_sphere(p.radius, p.seed, i);
}

/* sqrt(n) / 8 clusters (at least 1) with centres in [0.1, 0.9)^3; sphere i belongs to cluster
   i mod K, offset on each axis by 0.08 * (u1 + u2 + u3 - 1.5), a bell of width about 0.05;
   radius r / 2. Dense clumps in empty space: the case for cutting where the objects are. */
Sphere clustered(const SceneParams& p, uint64_t i) {
  const uint64_t clusters = std::max<uint64_t>(1, uint64_t(std::sqrt(double(p.n)) / 8));
  SplitMix64 c = SplitMix64::after(p.seed ^ kClusterSalt, 3 * (i % clusters));
  Vec3 centre{};
  for (int a = 0; a < 3; ++a) centre[a] = 0.1f + 0.8f * c.next_float();
  SplitMix64 o = SplitMix64::after(p.seed, 9 * i);
  for (int a = 0; a < 3; ++a)
    centre[a] += 0.08f * (o.next_float() + o.next_float() + o.next_float() - 1.5f);
  return {centre, 0.5f * p.radius};
}

/* The uniform scene's centres with radii log-uniform from r / 8 to 8 r. */
Sphere mixed_radii(const SceneParams& p, uint64_t i) {
  Sphere s = uniform_sphere(p.radius, p.seed, i);
  SplitMix64 r = SplitMix64::after(p.seed ^ kRadiusSalt, i);
  s.radius = p.radius * std::exp2(6.0f * r.next_float() - 3.0f);
  return s;
}

/* The uniform scene, but sphere 0 is a ground of radius 1000 whose top is the plane y = 0 under
   the cube: one box spanning everything, which median splits cannot cut away. */
Sphere ground(const SceneParams& p, uint64_t i) {
  if (i == 0) return {{0.5f, -1000.0f, 0.5f}, 1000.0f};
  return uniform_sphere(p.radius, p.seed, i);
}

constexpr std::array kFamilies{
    SceneFamily{"uniform", "the homework's: centres uniform in the unit cube, r = 0.25/cbrt(N)",
                uniform},
    SceneFamily{"clustered", "sqrt(N)/8 dense clusters of spheres of radius r/2", clustered},
    SceneFamily{"mixed_radii", "uniform centres, radii log-uniform from r/8 to 8r", mixed_radii},
    SceneFamily{"ground", "uniform, but sphere 0 is a ground of radius 1000 under the cube",
                ground},
};

}  // namespace

std::span<const SceneFamily> scene_families() {
  return kFamilies;
}

const SceneFamily* find_scene_family(std::string_view name) {
  return find_named(scene_families(), name);
}

Scene make_scene(const SceneFamily& family, uint64_t n, uint64_t seed) {
  Scene scene{Buffer<Sphere>(n), seed};
  const SceneParams p = family.params(n, seed);
  for (uint64_t i = 0; i < n; ++i) scene.spheres[i] = family.sphere(p, i);
  return scene;
}

}  // namespace bvhlab
