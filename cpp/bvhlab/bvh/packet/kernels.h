#pragma once
// The two operations of a packet traversal, for the 16 lanes of a RayPacket: a box test (which
// lanes enter a box before their nearest hit) and a leaf (each lane's nearest sphere so far).
// Two kernels: a portable loop over lanes that calls the single-ray code (slab.h's Williams test,
// sphere.h's intersect), and AVX-512 that does the same arithmetic in the same order one lane a
// ray, so its entries and hit distances are the single-ray ones bit for bit (no fused
// multiply-add: the build passes -ffp-contract=off, and the scalar code is compiled likewise).

#include <immintrin.h>

#include <cstdint>
#include <limits>
#include <span>

#include "bvhlab/bvh/packet/packet.h"
#include "bvhlab/geom/aabb.h"
#include "bvhlab/geom/slab.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/util/cpu_features.h"

namespace bvhlab {

struct PacketScalar {
  /* The lanes of `mask` that enter `box` within [tmin, best t]; their entries into `entry`. */
  static LaneMask box(const Aabb& box, const RayPacket& p, const PacketHits& best, LaneMask mask,
                      float* entry) {
    LaneMask hit = 0;
    for (LaneMask m = mask; m != 0; m &= m - 1) {
      const int l = __builtin_ctz(m);
      entry[l] = SlabWilliams::entry(box, p.inv[l], p.tmin[l], best.t[l]);
      hit |= entry[l] != kMissed ? LaneMask{1} << l : 0;
    }
    return hit;
  }

  /* Sphere i of leaf_spheres[first, first + count) against the lanes of `mask`, keeping hit.h's
     rule per lane (an exact tie in t goes to the lower primitive index). */
  static void leaf(std::span<const uint32_t> prim_ids, std::span<const Sphere> spheres,
                   uint32_t first, uint32_t count, const RayPacket& p, LaneMask mask,
                   PacketHits& best) {
    for (uint32_t i = first; i < first + count; ++i)
      for (LaneMask m = mask; m != 0; m &= m - 1) {
        const int l = __builtin_ctz(m);
        const float t = intersect(spheres[i], p.rays[l], best.t[l]);
        if (t == std::numeric_limits<float>::infinity()) continue;
        const Hit hit{t, prim_ids[i], i};
        if (hit.improves_on(best[l])) best.t[l] = t, best.prim[l] = hit.prim, best.leaf[l] = i;
      }
  }
};

struct PacketAvx512 {
  /* As PacketScalar::box: per axis the lane's sign picks the near and far plane, t = (plane -
     origin) * (1/d), and the interval narrows by maxps(near, lo) = `near > lo ? near : lo` and
     minps(far, hi) = `far < hi ? far : hi`, as SlabWilliams does. */
  BVHLAB_AVX512 static LaneMask box(const Aabb& box, const RayPacket& p, const PacketHits& best,
                                    LaneMask mask, float* entry) {
    __m512 lo = _mm512_load_ps(p.tmin), hi = _mm512_load_ps(best.t);
    for (int a = 0; a < 3; ++a) {
      const __mmask16 neg = __mmask16(p.negative[a]);
      const __m512 low = _mm512_set1_ps(box.lo[a]), high = _mm512_set1_ps(box.hi[a]);
      const __m512 o = _mm512_load_ps(p.origin[a]), inv = _mm512_load_ps(p.inv_dir[a]);
      const __m512 near =
          _mm512_mul_ps(_mm512_sub_ps(_mm512_mask_blend_ps(neg, low, high), o), inv);
      const __m512 far = _mm512_mul_ps(_mm512_sub_ps(_mm512_mask_blend_ps(neg, high, low), o), inv);
      lo = max(near, lo);
      hi = min(far, hi);
    }
    _mm512_store_ps(entry, lo);
    return _mm512_mask_cmp_ps_mask(__mmask16(mask), lo, hi, _CMP_LE_OQ);
  }

  /* The rays of a packet and their nearest hits so far, held in registers across sphere tests. */
  struct Lanes {
    __m512 ox, oy, oz, dx, dy, dz, tmin;
    __m512 best_t;
    __m512i best_prim, best_leaf;
  };
  BVHLAB_AVX512 static Lanes load(const RayPacket& p, const PacketHits& best) {
    return {_mm512_load_ps(p.origin[0]), _mm512_load_ps(p.origin[1]), _mm512_load_ps(p.origin[2]),
            _mm512_load_ps(p.dir[0]),    _mm512_load_ps(p.dir[1]),    _mm512_load_ps(p.dir[2]),
            _mm512_load_ps(p.tmin),      _mm512_load_ps(best.t),      _mm512_load_si512(best.prim),
            _mm512_load_si512(best.leaf)};
  }
  BVHLAB_AVX512 static void store(const Lanes& lanes, PacketHits& best) {
    _mm512_store_ps(best.t, lanes.best_t);
    _mm512_store_si512(best.prim, lanes.best_prim);
    _mm512_store_si512(best.leaf, lanes.best_leaf);
  }

  /* sphere.h's intersect, lane by lane: the same operations in the same order (dot products
     summed x, y, then z; std::min(t0, t1) is minps(t1, t0) and std::max(t0, t1) maxps(t1, t0),
     NaN included), then hit.h's rule per lane, for the lanes of `mask`. */
  BVHLAB_AVX512 static void sphere(const Sphere& s, uint32_t prim_id, uint32_t leaf_id,
                                   LaneMask mask, Lanes& l) {
    const __m512 sign = _mm512_set1_ps(-0.0f);
    const __m512 fx = _mm512_sub_ps(l.ox, _mm512_set1_ps(s.center.x));
    const __m512 fy = _mm512_sub_ps(l.oy, _mm512_set1_ps(s.center.y));
    const __m512 fz = _mm512_sub_ps(l.oz, _mm512_set1_ps(s.center.z));
    const __m512 b = bits_xor(dot(fx, fy, fz, l.dx, l.dy, l.dz), sign);
    const __m512 lx = _mm512_add_ps(fx, _mm512_mul_ps(b, l.dx));
    const __m512 ly = _mm512_add_ps(fy, _mm512_mul_ps(b, l.dy));
    const __m512 lz = _mm512_add_ps(fz, _mm512_mul_ps(b, l.dz));
    const __m512 r2 = _mm512_set1_ps(s.radius * s.radius);
    const __m512 disc = _mm512_sub_ps(r2, dot(lx, ly, lz, lx, ly, lz));
    const __mmask16 touches =
        _mm512_mask_cmp_ps_mask(__mmask16(mask), disc, _mm512_setzero_ps(), _CMP_NLT_UQ);
    if (touches == 0) return;
    const __m512 c = _mm512_sub_ps(dot(fx, fy, fz, fx, fy, fz), r2);
    const __m512 root = sqrt(disc);
    const __m512 q = _mm512_add_ps(b, copysign(root, b));
    const __m512 t0 = _mm512_div_ps(c, q), t1 = q;
    const __m512 near = min(t1, t0), far = max(t1, t0);
    const __mmask16 near_ok = in_range(near, l.tmin, l.best_t, touches);
    const __mmask16 far_ok = in_range(far, l.tmin, l.best_t, touches) & ~near_ok;
    const __m512 t = _mm512_mask_blend_ps(near_ok, far, near);
    const __mmask16 hit = near_ok | far_ok;
    if (hit == 0) return;
    const __m512i prim = _mm512_set1_epi32(int(prim_id));
    const __mmask16 better = _mm512_mask_cmp_ps_mask(hit, t, l.best_t, _CMP_LT_OQ) |
                             (_mm512_mask_cmp_ps_mask(hit, t, l.best_t, _CMP_EQ_OQ) &
                              _mm512_cmplt_epu32_mask(prim, l.best_prim));
    l.best_t = _mm512_mask_blend_ps(better, l.best_t, t);
    l.best_prim = _mm512_mask_blend_epi32(better, l.best_prim, prim);
    l.best_leaf = _mm512_mask_blend_epi32(better, l.best_leaf, _mm512_set1_epi32(int(leaf_id)));
  }

  /* As PacketScalar::leaf, a sphere at a time in registers. */
  BVHLAB_AVX512 static void leaf(std::span<const uint32_t> prim_ids,
                                 std::span<const Sphere> spheres, uint32_t first, uint32_t count,
                                 const RayPacket& p, LaneMask mask, PacketHits& best) {
    Lanes lanes = load(p, best);
    for (uint32_t i = first; i < first + count; ++i)
      sphere(spheres[i], prim_ids[i], i, mask, lanes);
    store(lanes, best);
  }

 private:
  /* maxps(a, b) = a > b ? a : b, minps(a, b) = a < b ? a : b, and sqrt, through the masked forms
     with every lane set: GCC 12's unmasked ones start from `__m512 __Y = __Y;`, which
     -Wmaybe-uninitialized reports wherever they inline (GCC bug 105593). */
  static constexpr __mmask16 kAll = 0xFFFF;
  BVHLAB_AVX512 static __m512 max(__m512 a, __m512 b) { return _mm512_mask_max_ps(a, kAll, a, b); }
  BVHLAB_AVX512 static __m512 min(__m512 a, __m512 b) { return _mm512_mask_min_ps(a, kAll, a, b); }
  BVHLAB_AVX512 static __m512 sqrt(__m512 a) { return _mm512_mask_sqrt_ps(a, kAll, a); }
  /* Float bit operations through the integer ones of AVX-512F (the float forms need DQ). */
  BVHLAB_AVX512 static __m512 bits_xor(__m512 a, __m512 b) {
    return _mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(a), _mm512_castps_si512(b)));
  }
  /* std::copysign: the magnitude of m with the sign bit of s. */
  BVHLAB_AVX512 static __m512 copysign(__m512 m, __m512 s) {
    const __m512i sign = _mm512_set1_epi32(int(0x80000000u));
    return _mm512_castsi512_ps(_mm512_ternarylogic_epi32(
        sign, _mm512_castps_si512(s), _mm512_castps_si512(m), 0xCA));  // A ? B : C
  }
  /* vec3.h's dot: (ax*bx + ay*by) + az*bz. */
  BVHLAB_AVX512 static __m512 dot(__m512 ax, __m512 ay, __m512 az, __m512 bx, __m512 by,
                                  __m512 bz) {
    return _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(ax, bx), _mm512_mul_ps(ay, by)),
                         _mm512_mul_ps(az, bz));
  }
  /* t >= tmin && t <= tmax, ordered (false on NaN), within `mask`. */
  BVHLAB_AVX512 static __mmask16 in_range(__m512 t, __m512 tmin, __m512 tmax, __mmask16 mask) {
    return _mm512_mask_cmp_ps_mask(_mm512_mask_cmp_ps_mask(mask, t, tmin, _CMP_GE_OQ), t, tmax,
                                   _CMP_LE_OQ);
  }
};

}  // namespace bvhlab
