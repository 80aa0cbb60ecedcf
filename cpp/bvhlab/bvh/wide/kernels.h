#pragma once
// The 8-wide node test: all of a WideNode's child boxes against one ray, as the Williams test of
// slab.h does one box, with the same arithmetic lane by lane, so every path gives the scalar
// test's entries bit for bit: per axis the ray's sign picks the near and far rows (RayInv has
// made -0 +0, so a zero component has 1/d = +inf and one sign), t = (plane - origin) * (1/d) with
// no fused multiply-add, and the interval is narrowed by `near > tmin ? near : tmin` and
// `far < tmax ? far : tmax`, which is what maxps/minps compute, so the NaN of 0 * inf (an origin
// on a slab plane of a zero component) leaves the interval as it was. A child is hit if
// tmin <= tmax (ordered: never on NaN). Each kernel writes the hit children's entries and lanes,
// compacted, in lane order, and returns how many.

#include <immintrin.h>

#include <cstdint>

#include "bvhlab/bvh/wide/wide_bvh.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/util/cpu_features.h"

namespace bvhlab {

/* Per ray: origin, 1/d, and which bounds row is each axis' near and far plane. */
struct WideRay {
  float origin[3], inv_dir[3];
  int near_row[3], far_row[3];

  explicit WideRay(const RayInv& r) {
    for (int a = 0; a < 3; ++a) {
      origin[a] = r.origin[a];
      inv_dir[a] = r.inv_dir[a];
      near_row[a] = r.sign[a] != 0 ? a + 3 : a;
      far_row[a] = r.sign[a] != 0 ? a : a + 3;
    }
  }
};

struct WideScalar {
  static int test(const WideNode& node, const WideRay& r, float tmin, float tmax, float* dist,
                  uint32_t* lanes) {
    int k = 0;
    for (int lane = 0; lane < kWidth; ++lane) {
      float lo = tmin, hi = tmax;
      for (int a = 0; a < 3; ++a) {
        const float near = (node.bounds[r.near_row[a]][lane] - r.origin[a]) * r.inv_dir[a];
        const float far = (node.bounds[r.far_row[a]][lane] - r.origin[a]) * r.inv_dir[a];
        lo = near > lo ? near : lo;
        hi = far < hi ? far : hi;
      }
      if (lo <= hi) dist[k] = lo, lanes[k++] = uint32_t(lane);
    }
    return k;
  }
};

/* The entry vector (tmin per lane) and tmax per lane; AVX2 and AVX-512 alike. */
struct Interval8 {
  __m256 lo, hi;
};
BVHLAB_AVX2 inline Interval8 slabs8(const WideNode& node, const WideRay& r, float tmin,
                                    float tmax) {
  __m256 lo = _mm256_set1_ps(tmin), hi = _mm256_set1_ps(tmax);
  for (int a = 0; a < 3; ++a) {
    const __m256 o = _mm256_set1_ps(r.origin[a]), inv = _mm256_set1_ps(r.inv_dir[a]);
    const __m256 near =
        _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(node.bounds[r.near_row[a]]), o), inv);
    const __m256 far =
        _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(node.bounds[r.far_row[a]]), o), inv);
    lo = _mm256_max_ps(near, lo);  // near > lo ? near : lo
    hi = _mm256_min_ps(far, hi);   // far < hi ? far : hi
  }
  return {lo, hi};
}

struct WideAvx2 {
  BVHLAB_AVX2 static int test(const WideNode& node, const WideRay& r, float tmin, float tmax,
                              float* dist, uint32_t* lanes) {
    const Interval8 t = slabs8(node, r, tmin, tmax);
    unsigned mask = unsigned(_mm256_movemask_ps(_mm256_cmp_ps(t.lo, t.hi, _CMP_LE_OQ)));
    alignas(32) float entry[kWidth];
    _mm256_store_ps(entry, t.lo);
    int k = 0;
    for (; mask != 0; mask &= mask - 1) {
      const uint32_t lane = uint32_t(__builtin_ctz(mask));
      dist[k] = entry[lane];
      lanes[k++] = lane;
    }
    return k;
  }
};

/* AVX-512VL: the comparison gives a mask register, and compress packs the hit lanes. */
struct WideAvx512 {
  BVHLAB_AVX512 static int test(const WideNode& node, const WideRay& r, float tmin, float tmax,
                                float* dist, uint32_t* lanes) {
    const Interval8 t = slabs8(node, r, tmin, tmax);
    const __mmask8 mask = _mm256_cmp_ps_mask(t.lo, t.hi, _CMP_LE_OQ);
    _mm256_storeu_ps(dist, _mm256_maskz_compress_ps(mask, t.lo));
    const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(lanes), _mm256_maskz_compress_epi32(mask, iota));
    return __builtin_popcount(unsigned(mask));
  }
};

}  // namespace bvhlab
