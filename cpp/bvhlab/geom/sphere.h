#pragma once
// A sphere and its ray intersection, in float but robust (Haines et al., "Precision Improvements
// for Ray/Sphere Intersection", Ray Tracing Gems, 2019, section 7.3).

#include <cmath>
#include <limits>

#include "bvhlab/geom/aabb.h"
#include "bvhlab/geom/ray.h"

namespace bvhlab {

struct Sphere {
  Vec3 center;
  float radius;
};

inline Aabb bounds(const Sphere& s) {
  const Vec3 r{s.radius, s.radius, s.radius};
  return {s.center - r, s.center + r};
}

/* The nearest t in [ray.tmin, tmax] where the ray meets the sphere, or +inf. The discriminant is
   taken from the distance of the centre to the ray's line, not b*b - c, which cancels
   catastrophically for small spheres far away. `ray.dir` must be unit length. */
inline float intersect(const Sphere& s, const Ray& ray, float tmax) {
  const Vec3 f = ray.origin - s.center;
  const float b = -dot(f, ray.dir);
  const Vec3 l = f + b * ray.dir;
  const float r2 = s.radius * s.radius;
  const float discriminant = r2 - dot(l, l);
  constexpr float miss = std::numeric_limits<float>::infinity();
  if (discriminant < 0.0f) return miss;
  const float c = dot(f, f) - r2;
  const float q = b + std::copysign(std::sqrt(discriminant), b);
  const float t0 = c / q, t1 = q;
  const float near = std::min(t0, t1), far = std::max(t0, t1);
  if (near >= ray.tmin && near <= tmax) return near;
  if (far >= ray.tmin && far <= tmax) return far;
  return miss;
}

}  // namespace bvhlab
