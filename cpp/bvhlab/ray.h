#pragma once
// A ray with its valid interval [tmin, tmax], and the per-ray data that box tests precompute.

#include <limits>

#include "vec3.h"

namespace bvhlab {

struct Ray {
  Vec3 origin;
  Vec3 dir;
  float tmin = 0.0f;
  float tmax = std::numeric_limits<float>::infinity();
};

/* Precomputed once per ray (Williams et al. 2005): 1/d is +-inf for a +-0 component, and the
   sign bit (not d < 0, which misses -0) picks the near and far slab planes. */
struct RayInv {
  Vec3 origin;
  Vec3 inv_dir;
  int sign[3];

  explicit RayInv(const Ray& ray) : origin(ray.origin) {
    for (int a = 0; a < 3; ++a) {
      inv_dir[a] = 1.0f / ray.dir[a];
      sign[a] = std::signbit(ray.dir[a]) ? 1 : 0;
    }
  }
};

}  // namespace bvhlab
