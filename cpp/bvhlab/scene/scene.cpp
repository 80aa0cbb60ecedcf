#include "bvhlab/scene/scene.h"

#include <cmath>

#include "bvhlab/geom/rng.h"

namespace bvhlab {

float uniform_radius(uint64_t n) {
  return 0.25f / std::cbrt(float(n));
}

Sphere uniform_sphere(float radius, uint64_t seed, uint64_t i) {
  SplitMix64 rng = SplitMix64::after(seed, 3 * i);
  const float x = rng.next_float();
  const float y = rng.next_float();
  const float z = rng.next_float();
  return {{x, y, z}, radius};
}

Scene make_uniform_scene(uint64_t n, uint64_t seed) {
  Scene scene{Buffer<Sphere>(n), seed};
  const float r = uniform_radius(n);
  for (uint64_t i = 0; i < n; ++i) scene.spheres[i] = uniform_sphere(r, seed, i);
  return scene;
}

}  // namespace bvhlab
