#pragma once
// An axis-aligned bounding box, closed: points on its faces are inside.

#include <algorithm>
#include <limits>

#include "bvhlab/geom/vec3.h"

namespace bvhlab {

struct Aabb {
  Vec3 lo, hi;

  static constexpr Aabb empty() {
    constexpr float inf = std::numeric_limits<float>::infinity();
    return {{inf, inf, inf}, {-inf, -inf, -inf}};
  }
  constexpr Vec3 extent() const { return hi - lo; }
  constexpr float half_area() const {
    const Vec3 e = extent();
    return e.x * e.y + e.y * e.z + e.z * e.x;
  }
  constexpr bool contains(const Aabb& b) const {
    return lo.x <= b.lo.x && lo.y <= b.lo.y && lo.z <= b.lo.z && b.hi.x <= hi.x && b.hi.y <= hi.y &&
           b.hi.z <= hi.z;
  }
  /* The axis (0, 1, 2 for x, y, z) of the longest extent; ties go to the lower axis. */
  constexpr int longest_axis() const {
    const Vec3 e = extent();
    return e.x >= e.y ? (e.x >= e.z ? 0 : 2) : (e.y >= e.z ? 1 : 2);
  }
};

constexpr Aabb merge(const Aabb& a, const Aabb& b) {
  return {{std::min(a.lo.x, b.lo.x), std::min(a.lo.y, b.lo.y), std::min(a.lo.z, b.lo.z)},
          {std::max(a.hi.x, b.hi.x), std::max(a.hi.y, b.hi.y), std::max(a.hi.z, b.hi.z)}};
}

}  // namespace bvhlab
