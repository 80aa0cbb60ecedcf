#pragma once
// Ray-box slab tests (Kay and Kajiya 1986), one struct per variant behind one interface:
//   static float entry(const Aabb&, const RayInv&, float tmin, float tmax)
// returns where the ray enters the box within [tmin, tmax], or +inf where it misses. Boxes are
// closed: a ray that only touches a face, edge or corner hits it. A ray parallel to a slab and
// exactly on one of its planes gives 0 * inf = NaN there; every variant orders its comparisons
// so that a NaN leaves the interval as it was (the ray runs inside the slab), given RayInv's
// single sign for zero. Adding a variant: a struct here, its type in Slabs below (which every
// homework traversal, the box-test tests and the slab_test experiment take it from), and, if it
// needs one, a test of its own in slab_test.cpp. SlabTwice, at the end, is an instrument.

#include <immintrin.h>

#include <limits>
#include <tuple>

#include "bvhlab/geom/aabb.h"
#include "bvhlab/geom/ray.h"

namespace bvhlab {

inline constexpr float kMissed = std::numeric_limits<float>::infinity();

/* Smits 1998, "Efficiency Issues for Ray Tracing": per axis, a branch on the direction's sign,
   two divisions, and an early exit as soon as the interval is empty. Smits branches on d >= 0,
   which sends d = -0 down the wrong side (Williams et al. 2005); here RayInv's sign decides. */
struct SlabSmits {
  static constexpr const char* kName = "smits";

  static float entry(const Aabb& box, const RayInv& r, float tmin, float tmax) {
    for (int a = 0; a < 3; ++a) {
      float t0, t1;
      if (r.sign[a] == 0) {
        t0 = (box.lo[a] - r.origin[a]) / r.dir[a];
        t1 = (box.hi[a] - r.origin[a]) / r.dir[a];
      } else {
        t0 = (box.hi[a] - r.origin[a]) / r.dir[a];
        t1 = (box.lo[a] - r.origin[a]) / r.dir[a];
      }
      if (t0 > tmin) tmin = t0;
      if (t1 < tmax) tmax = t1;
      if (tmin > tmax) return kMissed;
    }
    return tmin;
  }
};

/* The homework's test, "written to minimize the number of branches at the expense of arithmetic
   expressions": the ray's sign picks the near and far planes (Williams et al. 2005, "An
   Efficient and Robust Ray-Box Intersection Algorithm"), so each axis costs two multiplies by
   the precomputed inverse and no swap, and there is one test at the end. */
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

/* Branchless min/max (Barnes 2011, "Fast, Branchless Ray/Bounding Box Intersections"): both
   planes' t, then min and max, which compile to minss/maxss. Operand order matters with NaN:
   `b < a ? b : a` keeps a NaN in a, `a > b ? a : b` keeps one in b, which is where each falls. */
struct SlabMinMax {
  static constexpr const char* kName = "minmax";

  static float entry(const Aabb& box, const RayInv& r, float tmin, float tmax) {
    for (int a = 0; a < 3; ++a) {
      const float t1 = (box.lo[a] - r.origin[a]) * r.inv_dir[a];
      const float t2 = (box.hi[a] - r.origin[a]) * r.inv_dir[a];
      const float near = t2 < t1 ? t2 : t1, far = t1 > t2 ? t1 : t2;
      tmin = near > tmin ? near : tmin;
      tmax = far < tmax ? far : tmax;
    }
    return tmin <= tmax ? tmin : kMissed;
  }
};

/* The same with Ize's robust padding (Ize 2013, "Robust BVH Ray Traversal", JCGT 2(2)): each
   slab's far t grows by 1 + 2 gamma(3), gamma(n) = n eps / (1 - n eps), so rounding can only
   add hits, never lose one. */
struct SlabMinMaxRobust {
  static constexpr const char* kName = "minmax_robust";
  static constexpr float kEps = 0x1p-24f;
  static constexpr float kPad = 1.0f + 2.0f * (3 * kEps / (1 - 3 * kEps));

  static float entry(const Aabb& box, const RayInv& r, float tmin, float tmax) {
    for (int a = 0; a < 3; ++a) {
      const float t1 = (box.lo[a] - r.origin[a]) * r.inv_dir[a];
      const float t2 = (box.hi[a] - r.origin[a]) * r.inv_dir[a];
      const float near = t2 < t1 ? t2 : t1, far = (t1 > t2 ? t1 : t2) * kPad;
      tmin = near > tmin ? near : tmin;
      tmax = far < tmax ? far : tmax;
    }
    return tmin <= tmax ? tmin : kMissed;
  }
};

/* The min/max test on x, y and z at once in SSE lanes. minps/maxps return their second operand
   when either is NaN, the same rule as the scalar ternaries above. The fourth lane is blended to
   the interval so it constrains nothing. */
struct SlabSimd {
  static constexpr const char* kName = "simd";

  static float entry(const Aabb& box, const RayInv& r, float tmin, float tmax) {
    const __m128 origin = _mm_setr_ps(r.origin.x, r.origin.y, r.origin.z, 0.0f);
    const __m128 inv = _mm_setr_ps(r.inv_dir.x, r.inv_dir.y, r.inv_dir.z, 0.0f);
    const __m128 lo = _mm_loadu_ps(&box.lo.x);          // lo.x lo.y lo.z hi.x
    const __m128 hi_shifted = _mm_loadu_ps(&box.lo.z);  // lo.z hi.x hi.y hi.z: stays in the box
    const __m128 hi = _mm_shuffle_ps(hi_shifted, hi_shifted, _MM_SHUFFLE(3, 3, 2, 1));
    const __m128 t1 = _mm_mul_ps(_mm_sub_ps(lo, origin), inv);
    const __m128 t2 = _mm_mul_ps(_mm_sub_ps(hi, origin), inv);
    const __m128 lower = _mm_set1_ps(tmin), upper = _mm_set1_ps(tmax);
    __m128 near = _mm_max_ps(_mm_min_ps(t2, t1), lower);
    __m128 far = _mm_min_ps(_mm_max_ps(t1, t2), upper);
    // Lane 3 from the interval by mask, not _mm_blend_ps: that is SSE4.1, which a build without
    // -march=native (the debug and sanitize presets) does not have, and fails to compile.
    const __m128 lane3 = _mm_castsi128_ps(_mm_setr_epi32(0, 0, 0, -1));
    near = _mm_or_ps(_mm_andnot_ps(lane3, near), _mm_and_ps(lane3, lower));
    far = _mm_or_ps(_mm_andnot_ps(lane3, far), _mm_and_ps(lane3, upper));
    near = _mm_max_ps(near, _mm_shuffle_ps(near, near, _MM_SHUFFLE(2, 3, 0, 1)));
    near = _mm_max_ps(near, _mm_shuffle_ps(near, near, _MM_SHUFFLE(1, 0, 3, 2)));
    far = _mm_min_ps(far, _mm_shuffle_ps(far, far, _MM_SHUFFLE(2, 3, 0, 1)));
    far = _mm_min_ps(far, _mm_shuffle_ps(far, far, _MM_SHUFFLE(1, 0, 3, 2)));
    const float entry = _mm_cvtss_f32(near);
    return entry <= _mm_cvtss_f32(far) ? entry : kMissed;
  }
};

/* Every box test, the homework's first: the registry of box tests (trace/traversals.cpp makes each
   homework traversal with each of them). */
using Slabs = std::tuple<SlabWilliams, SlabSmits, SlabMinMax, SlabMinMaxRobust, SlabSimd>;

/* An instrument, not a box test: Slab's test evaluated twice, answering exactly as Slab. Traced
   in Slab's place (trace/traversals.h's box_test_twice_traversal) it adds each box test's own
   cost once more, in situ: the extra time is what the box test costs where it runs. The second
   reads the box through a pointer the compiler cannot see through, so it cannot merge the two,
   and both decide the answer, so it cannot drop either. It has no kName and is not in Slabs:
   it is never one of the box tests. */
template <class Slab>
struct SlabTwice {
  static float entry(const Aabb& box, const RayInv& r, float tmin, float tmax) {
    const float first = Slab::entry(box, r, tmin, tmax);
    const Aabb* again = &box;
    asm volatile("" : "+r"(again));
    const float second = Slab::entry(*again, r, tmin, tmax);
    // The two are equal bit for bit (the same arithmetic on the same box): this is `first`.
    return first == second ? first : second;
  }
};

}  // namespace bvhlab
