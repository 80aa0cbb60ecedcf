#pragma once
// The 8-wide traversal's leaf test, one SIMD lane a sphere: up to 16 of a leaf's spheres against
// one ray at once (AVX-512), where the scalar test (bvh/traverse.h's test_bvh_leaf) takes them
// one after another. Each lane does sphere.h's intersect with the same operations in the same
// order (dot products summed x, y, then z; std::min(t0, t1) is minps(t1, t0), std::max(t0, t1)
// maxps(t1, t0), NaN included), so every lane's t is the scalar one bit for bit. All lanes are
// tested against the nearest hit at the leaf's entry, not the one the scalar loop has reached
// at that sphere: a sphere whose t passes only the older bound lies beyond the nearer hit
// found in the leaf, so the nearest of the lanes by hit.h's rule (then the lowest index on an
// exact tie) is the scalar loop's answer; an any-hit query takes the first lane that hits, the
// sphere the scalar loop stops at.

#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/trace/batch_fn.h"
#include "bvhlab/util/cpu_features.h"

namespace bvhlab {

struct SphereLanes16 {
  /* maxps, minps and sqrt through their masked forms with every lane set (GCC bug 105593: see
     bvh/packet/kernels.h). */
  static constexpr __mmask16 kAll = 0xFFFF;
  BVHLAB_AVX512 static __m512 min(__m512 a, __m512 b) { return _mm512_mask_min_ps(a, kAll, a, b); }
  BVHLAB_AVX512 static __m512 max(__m512 a, __m512 b) { return _mm512_mask_max_ps(a, kAll, a, b); }
  BVHLAB_AVX512 static __m512 sqrt(__m512 a) { return _mm512_mask_sqrt_ps(a, kAll, a); }
  BVHLAB_AVX512 static __m512 dot(__m512 ax, __m512 ay, __m512 az, __m512 bx, __m512 by,
                                  __m512 bz) {
    return _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(ax, bx), _mm512_mul_ps(ay, by)),
                         _mm512_mul_ps(az, bz));
  }
  BVHLAB_AVX512 static __m512 negate(__m512 a) {
    return _mm512_castsi512_ps(
        _mm512_xor_si512(_mm512_castps_si512(a), _mm512_set1_epi32(int(0x80000000u))));
  }
  BVHLAB_AVX512 static __m512 copysign(__m512 m, __m512 s) {
    return _mm512_castsi512_ps(_mm512_ternarylogic_epi32(
        _mm512_set1_epi32(int(0x80000000u)), _mm512_castps_si512(s), _mm512_castps_si512(m), 0xCA));
  }

  /* lo <= v <= hi, ordered (false on NaN), within `m`. */
  BVHLAB_AVX512 static __mmask16 in_range(__m512 v, __m512 lo, __m512 hi, __mmask16 m) {
    return _mm512_mask_cmp_ps_mask(_mm512_mask_cmp_ps_mask(m, v, lo, _CMP_GE_OQ), v, hi,
                                   _CMP_LE_OQ);
  }

  /* Spheres [0, n) of `s` (n <= 16), as x, y, z and radius rows, lane i sphere i; lanes past n
     are zero and no memory past the n-th sphere is read. */
  BVHLAB_AVX512 static void load(const Sphere* s, uint32_t n, __m512& x, __m512& y, __m512& z,
                                 __m512& r) {
    static_assert(sizeof(Sphere) == 4 * sizeof(float) && offsetof(Sphere, radius) == 12,
                  "a sphere is x, y, z and r, packed");
    const float* f = &s->center.x;
    __m512 v[4];
    for (uint32_t k = 0; k < 4; ++k) {
      const uint32_t in_block = n > 4 * k ? (n - 4 * k < 4 ? n - 4 * k : 4) : 0;
      // A block past the n-th sphere is not addressed at all, not even masked.
      v[k] = in_block == 0
                 ? _mm512_setzero_ps()
                 : _mm512_maskz_loadu_ps(__mmask16((1u << (4 * in_block)) - 1), f + 16 * k);
    }
    rows(v, x, y, z, r);
  }

  /* Four registers of four packed spheres each (x, y, z, r; register k spheres 4k to 4k + 3) as
     x, y, z and r rows, lane i sphere i. */
  BVHLAB_AVX512 static void rows(const __m512 (&v)[4], __m512& x, __m512& y, __m512& z, __m512& r) {
    // Two rounds of two-source permutes: (x, y) and (z, r) of spheres 0-7 and of 8-15, then
    // each row's two halves together.
    const __m512i xy = _mm512_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28, 1, 5, 9, 13, 17, 21, 25, 29);
    const __m512i zr =
        _mm512_setr_epi32(2, 6, 10, 14, 18, 22, 26, 30, 3, 7, 11, 15, 19, 23, 27, 31);
    const __m512 xy0 = _mm512_permutex2var_ps(v[0], xy, v[1]);
    const __m512 zr0 = _mm512_permutex2var_ps(v[0], zr, v[1]);
    const __m512 xy1 = _mm512_permutex2var_ps(v[2], xy, v[3]);
    const __m512 zr1 = _mm512_permutex2var_ps(v[2], zr, v[3]);
    const __m512i low = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23);
    const __m512i high =
        _mm512_setr_epi32(8, 9, 10, 11, 12, 13, 14, 15, 24, 25, 26, 27, 28, 29, 30, 31);
    x = _mm512_permutex2var_ps(xy0, low, xy1);
    y = _mm512_permutex2var_ps(xy0, high, xy1);
    z = _mm512_permutex2var_ps(zr0, low, zr1);
    r = _mm512_permutex2var_ps(zr0, high, zr1);
  }

  /* The lanes of spheres [0, n) that the ray hits in [ray.tmin, tmax], with each one's t. */
  BVHLAB_AVX512 static __mmask16 hits(const Sphere* s, uint32_t n, const Ray& ray, float tmax,
                                      __m512& t) {
    __m512 cx, cy, cz, radius;
    load(s, n, cx, cy, cz, radius);
    return hits(cx, cy, cz, radius, __mmask16((1u << n) - 1), ray, tmax, t);
  }

  /* The same for spheres already in rows, lane i sphere i, those of `lanes`. */
  BVHLAB_AVX512 static __mmask16 hits(__m512 cx, __m512 cy, __m512 cz, __m512 radius,
                                      __mmask16 lanes, const Ray& ray, float tmax, __m512& t) {
    const __m512 dx = _mm512_set1_ps(ray.dir.x), dy = _mm512_set1_ps(ray.dir.y),
                 dz = _mm512_set1_ps(ray.dir.z);
    const __m512 fx = _mm512_sub_ps(_mm512_set1_ps(ray.origin.x), cx);
    const __m512 fy = _mm512_sub_ps(_mm512_set1_ps(ray.origin.y), cy);
    const __m512 fz = _mm512_sub_ps(_mm512_set1_ps(ray.origin.z), cz);
    const __m512 b = negate(dot(fx, fy, fz, dx, dy, dz));
    const __m512 lx = _mm512_add_ps(fx, _mm512_mul_ps(b, dx));
    const __m512 ly = _mm512_add_ps(fy, _mm512_mul_ps(b, dy));
    const __m512 lz = _mm512_add_ps(fz, _mm512_mul_ps(b, dz));
    const __m512 r2 = _mm512_mul_ps(radius, radius);
    const __m512 disc = _mm512_sub_ps(r2, dot(lx, ly, lz, lx, ly, lz));
    const __mmask16 touches =
        _mm512_mask_cmp_ps_mask(lanes, disc, _mm512_setzero_ps(), _CMP_NLT_UQ);
    if (touches == 0) return 0;
    const __m512 c = _mm512_sub_ps(dot(fx, fy, fz, fx, fy, fz), r2);
    const __m512 q = _mm512_add_ps(b, copysign(sqrt(disc), b));
    const __m512 t0 = _mm512_div_ps(c, q), t1 = q;
    const __m512 near = min(t1, t0), far = max(t1, t0);
    const __m512 lo = _mm512_set1_ps(ray.tmin), hi = _mm512_set1_ps(tmax);
    const __mmask16 near_ok = in_range(near, lo, hi, touches);
    const __mmask16 far_ok = in_range(far, lo, hi, touches) & ~near_ok;
    t = _mm512_mask_blend_ps(near_ok, far, near);
    // intersect() answers +inf for a miss, so a t of +inf is one.
    return _mm512_mask_cmp_ps_mask(
        near_ok | far_ok, t, _mm512_set1_ps(std::numeric_limits<float>::infinity()), _CMP_NEQ_OQ);
  }

  /* test_bvh_leaf's answer: the nearest of leaf_spheres[first, first + count) into `best`, and
     whether an any-hit query is answered; counts every sphere a lane tested. */
  template <Query query, class Stats>
  BVHLAB_AVX512 static bool leaf(std::span<const uint32_t> prim_ids,
                                 std::span<const Sphere> spheres, uint32_t first, uint32_t count,
                                 const Ray& ray, Hit& best, Stats& stats) {
    for (uint32_t block = first; block < first + count; block += 16) {
      const uint32_t n = first + count - block < 16 ? first + count - block : 16;
      // Every lane is a sphere test; a loop, as NoStats's counters only take ++.
      for (uint32_t i = 0; i < n; ++i) ++stats.sphere_tests;
      __m512 t;
      const __mmask16 hit = hits(&spheres[block], n, ray, best.t, t);
      if (hit == 0) continue;
      alignas(64) float ts[16];
      _mm512_store_ps(ts, t);
      if constexpr (query == Query::any) {
        const uint32_t i = block + uint32_t(__builtin_ctz(hit));
        const Hit h{ts[i - block], prim_ids[i], i};
        if (h.improves_on(best)) best = h;
        return true;
      }
      for (unsigned m = hit; m != 0; m &= m - 1) {  // rarely more than one
        const uint32_t i = block + uint32_t(__builtin_ctz(m));
        const Hit h{ts[i - block], prim_ids[i], i};
        if (h.improves_on(best)) best = h;
      }
    }
    return false;
  }
};

}  // namespace bvhlab
