#pragma once
// A primitive reference for the SAH builders (Wald 2007's "primitive references"): its box in SSE
// lanes with its index, so that growing a box and binning are a few vector operations a primitive,
// and a builder's passes read its references sequentially.

#include <immintrin.h>

#include <cstdint>
#include <limits>

#include "bvhlab/geom/aabb.h"

namespace bvhlab {

inline float lane(__m128 v, int i) {
  alignas(16) float f[4];
  _mm_store_ps(f, v);
  return f[i];
}

/* A box in SSE lanes 1 to 3 (x, y, z), 32 bytes. Lane 0 of lo holds the index's bits (below
   2^30) with bit 30 set, which makes them a normal float or NaN: small integers' bits are
   denormals, which are slow in arithmetic. No result read below comes from lane 0. */
struct PrimRef {
  __m128 lo, hi;

  static constexpr uint32_t kTag = 1u << 30;
  PrimRef() = default;
  PrimRef(const Aabb& b, uint32_t id)
      : lo(_mm_setr_ps(0, b.lo.x, b.lo.y, b.lo.z)), hi(_mm_setr_ps(0, b.hi.x, b.hi.y, b.hi.z)) {
    set_id(id);
  }
  uint32_t id() const { return uint32_t(_mm_cvtsi128_si32(_mm_castps_si128(lo))) & (kTag - 1); }
  void set_id(uint32_t id) {
    lo = _mm_move_ss(lo, _mm_castsi128_ps(_mm_cvtsi32_si128(int(id | kTag))));
  }
  /* Twice the centroid, lane 0 cleared. */
  __m128 centroid2() const {
    return _mm_and_ps(_mm_add_ps(lo, hi), _mm_castsi128_ps(_mm_setr_epi32(0, -1, -1, -1)));
  }
};

/* A growing box in PrimRef's lanes. */
struct Box4 {
  __m128 lo = _mm_set1_ps(std::numeric_limits<float>::infinity());
  __m128 hi = _mm_set1_ps(-std::numeric_limits<float>::infinity());

  void grow(__m128 l, __m128 h) { lo = _mm_min_ps(lo, l), hi = _mm_max_ps(hi, h); }
  void grow(const Box4& b) { grow(b.lo, b.hi); }
  void grow(const PrimRef& r) { grow(r.lo, r.hi); }
  Aabb aabb() const {
    return {{lane(lo, 1), lane(lo, 2), lane(lo, 3)}, {lane(hi, 1), lane(hi, 2), lane(hi, 3)}};
  }
  /* As Aabb::half_area, in the same order, (x*y + y*z) + z*x, without leaving the registers. */
  float half_area() const {
    const __m128 e = _mm_sub_ps(hi, lo);  // (_, x, y, z)
    const __m128 p =
        _mm_mul_ps(e, _mm_shuffle_ps(e, e, _MM_SHUFFLE(1, 3, 2, 0)));  // (_, xy, yz, zx)
    const __m128 xy = _mm_shuffle_ps(p, p, 1), yz = _mm_shuffle_ps(p, p, 2),
                 zx = _mm_shuffle_ps(p, p, 3);
    return _mm_cvtss_f32(_mm_add_ss(_mm_add_ss(xy, yz), zx));
  }
};

}  // namespace bvhlab
