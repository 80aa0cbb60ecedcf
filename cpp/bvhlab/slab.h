#pragma once
// Ray-box slab tests (Kay and Kajiya 1986), one struct per variant behind one interface:
//   static float entry(const Aabb&, const RayInv&, float tmin, float tmax)
// returns where the ray enters the box within [tmin, tmax], or +inf where it misses. Boxes are
// closed: a ray that only touches a face, edge or corner hits it.

#include <limits>

#include "aabb.h"
#include "ray.h"

namespace bvhlab {

inline constexpr float kMissed = std::numeric_limits<float>::infinity();

/* The homework's test, "written to minimize the number of branches at the expense of arithmetic
   expressions": the ray's sign picks the near and far planes (Williams et al. 2005, "An
   Efficient and Robust Ray-Box Intersection Algorithm"), so each axis costs two multiplies and no
   swap. A +-0 component gives +-inf and, for an origin on that slab plane, 0 * inf = NaN; the
   comparisons are ordered so a NaN leaves the interval as it was: the ray runs inside the plane. */
struct SlabWilliams {
  static constexpr const char* kName = "williams";

  static float entry(const Aabb& box, const RayInv& r, float tmin, float tmax) {
    for (int a = 0; a < 3; ++a) {
      const float near = ((r.sign[a] != 0 ? box.hi[a] : box.lo[a]) - r.origin[a]) * r.inv_dir[a];
      const float far = ((r.sign[a] != 0 ? box.lo[a] : box.hi[a]) - r.origin[a]) * r.inv_dir[a];
      tmin = near > tmin ? near : tmin;
      tmax = far < tmax ? far : tmax;
    }
    return tmin <= tmax ? tmin : kMissed;
  }
};

}  // namespace bvhlab
