#include "scene.h"

#include <cmath>

#include "rng.h"

namespace bvhlab {

float uniform_radius(uint64_t n) { return 0.25f / std::cbrt(float(n)); }

Scene make_uniform_scene(uint64_t n, uint64_t seed) {
  Scene scene{Buffer<Sphere>(n), seed};
  SplitMix64 rng(seed);
  const float r = uniform_radius(n);
  for (Sphere& s : scene.spheres) {
    const float x = rng.next_float();
    const float y = rng.next_float();
    const float z = rng.next_float();
    s = {{x, y, z}, r};
  }
  return scene;
}

}  // namespace bvhlab
