#pragma once
// The double-precision reference every traversal and variant is checked against: brute force
// over all spheres, sharing no code with the float path.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>

#include "bvhlab/geom/aabb.h"
#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/geom/sphere.h"

namespace bvhlab {

inline constexpr double kInfD = std::numeric_limits<double>::infinity();

/* A ray-sphere hit in double: t solves |o + t d - c| = r for the ray's float direction (not
   quite unit length). `margin` is (r^2 - distance^2) / r^2, near 0 for a tangent ray. */
struct RefSphereHit {
  double t = kInfD;
  double margin = -kInfD;
};

inline RefSphereHit intersect_double(const Sphere& s, const Ray& ray) {
  const double o[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
  const double d[3] = {ray.dir.x, ray.dir.y, ray.dir.z};
  const double c[3] = {s.center.x, s.center.y, s.center.z};
  const double r = s.radius;
  double f[3], fd = 0, dd = 0;
  for (int a = 0; a < 3; ++a) {
    f[a] = o[a] - c[a];
    fd += f[a] * d[a];
    dd += d[a] * d[a];
  }
  const double mid = -fd / dd;  // t of the closest approach
  double l2 = 0;
  for (int a = 0; a < 3; ++a) l2 += (f[a] + mid * d[a]) * (f[a] + mid * d[a]);
  RefSphereHit hit;
  hit.margin = (r * r - l2) / (r * r);
  if (l2 > r * r) return hit;
  const double half = std::sqrt((r * r - l2) / dd);
  const double tmin = ray.tmin, tmax = ray.tmax;
  if (mid - half >= tmin && mid - half <= tmax) {
    hit.t = mid - half;
  } else if (mid + half >= tmin && mid + half <= tmax) {
    hit.t = mid + half;
  }
  return hit;
}

struct RefHit {
  double t = kInfD;
  uint32_t prim = kNoHit;
};

/* The nearest sphere in double; an exact tie keeps the lower index. */
inline RefHit brute_force_double(std::span<const Sphere> spheres, const Ray& ray) {
  RefHit best;
  for (uint32_t i = 0; i < spheres.size(); ++i) {
    const double t = intersect_double(spheres[i], ray).t;
    if (t < best.t) best = {t, i};
  }
  return best;
}

/* Whether a float answer (sphere a) and the double one (sphere b) may disagree only because the
   ray is ill-conditioned: it grazes one of them to within float precision, or meets both at t
   equal to within float precision. */
inline bool ill_conditioned(std::span<const Sphere> spheres, const Ray& ray, uint32_t a,
                            uint32_t b) {
  constexpr double kGraze = 1e-4, kTie = 1e-5;
  RefSphereHit ha, hb;
  if (a != kNoHit) ha = intersect_double(spheres[a], ray);
  if (b != kNoHit) hb = intersect_double(spheres[b], ray);
  if (a != kNoHit && std::abs(ha.margin) < kGraze) return true;
  if (b != kNoHit && std::abs(hb.margin) < kGraze) return true;
  return a != kNoHit && b != kNoHit && std::abs(ha.t - hb.t) <= kTie * std::abs(hb.t);
}

/* The closed box's entry within [tmin, tmax] in double, dividing per axis: what every slab test
   must answer. A zero direction component leaves the interval alone if the origin lies in that
   slab (its planes included) and misses otherwise. `lo` and `hi` are the final interval, whose
   gap tells how close to grazing the ray is. */
struct RefBoxEntry {
  double entry, lo, hi;
};

inline RefBoxEntry box_entry_double(const Aabb& box, const Ray& ray, double tmin, double tmax) {
  for (int a = 0; a < 3; ++a) {
    const double o = ray.origin[a], d = ray.dir[a], lo = box.lo[a], hi = box.hi[a];
    if (d == 0.0) {
      if (o < lo || o > hi) return {kInfD, 1, 0};
      continue;
    }
    const double t0 = (lo - o) / d, t1 = (hi - o) / d;
    tmin = std::max(tmin, std::min(t0, t1));
    tmax = std::min(tmax, std::max(t0, t1));
  }
  return {tmin <= tmax ? tmin : kInfD, tmin, tmax};
}

}  // namespace bvhlab
