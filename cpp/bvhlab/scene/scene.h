#pragma once
// The homework's scene: N equal spheres with uniformly random centres in the unit cube.

#include <cstdint>

#include "bvhlab/geom/sphere.h"
#include "bvhlab/util/buffer.h"

namespace bvhlab {

inline constexpr uint64_t kDefaultSeed = 12345;

struct Scene {
  Buffer<Sphere> spheres;
  uint64_t seed = kDefaultSeed;
};

/* r = 0.25 / cbrt(N): the spheres fill a constant fraction of the cube whatever N is. */
float uniform_radius(uint64_t n);

/* Sphere i of the uniform scene of that radius: its centre is splitmix64(seed)'s outputs 3i, 3i+1,
   3i+2 as x, y, z (x then y then z for sphere 0, then sphere 1, and so on). */
Sphere uniform_sphere(float radius, uint64_t seed, uint64_t i);

Scene make_uniform_scene(uint64_t n, uint64_t seed = kDefaultSeed);

}  // namespace bvhlab
