#pragma once
// A ray with its valid interval [tmin, tmax], and the per-ray data that box tests precompute.

#include <cmath>
#include <limits>

#include "bvhlab/geom/vec3.h"

namespace bvhlab {

struct Ray {
  Vec3 origin;
  Vec3 dir;
  float tmin = 0.0f;
  float tmax = std::numeric_limits<float>::infinity();
};

/* Precomputed once per ray for the box tests (Williams et al. 2005). A -0 component becomes +0
   (d + 0 is +0 for either zero): the two zeros are one direction, and with a single sign every
   test can order its comparisons so that the NaN of 0 * inf, from an origin on a slab plane,
   means "inside this slab". 1/d is then +inf for a zero component. */
struct RayInv {
  Vec3 origin{};
  Vec3 dir{};
  Vec3 inv_dir{};
  int sign[3] = {}; /* 1 where the direction is negative: the far plane is then the lower one */

  RayInv() = default;
  explicit RayInv(const Ray& ray) : origin(ray.origin) {
    for (int a = 0; a < 3; ++a) {
      dir[a] = ray.dir[a] + 0.0f;
      inv_dir[a] = 1.0f / dir[a];
      sign[a] = std::signbit(dir[a]) ? 1 : 0;
    }
  }
};

}  // namespace bvhlab
