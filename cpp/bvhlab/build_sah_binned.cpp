// Binned SAH (Wald 2007, "On fast Construction of SAH-based Bounding Volume Hierarchies"): each
// node's primitives go into config.bins equal bins of their centroids' extent on each axis; the
// SAH is evaluated only at the bins' boundaries, from one sweep over the bins each way, and the
// cheapest of the three axes is taken. The primitives' boxes are partitioned in place with
// their indices (Wald's "primitive references"), so each node reads its run sequentially, and
// one pass bins all three axes, in SSE lanes. Where no axis has an extent (all centroids equal), or
// below kMedianDepth, a node is split at the object median of its centroids' longest axis.

#include <immintrin.h>
#include <algorithm>

#include <cmath>
#include <limits>

#include "bvh_top_down.h"

namespace bvhlab {

namespace {

/* A primitive's box in SSE lanes 1 to 3 (x, y, z), 32 bytes, so that binning and bounds are two
   vector operations a primitive. Lane 0 of lo holds the index's bits (below 2^30) with bit 30
   set, which makes them a normal float or NaN: small integers' bits are denormals, which are
   slow in arithmetic. No result read below comes from lane 0. */
struct PrimRef {
  __m128 lo, hi;

  static constexpr uint32_t kTag = 1u << 30;
  uint32_t id() const { return uint32_t(_mm_cvtsi128_si32(_mm_castps_si128(lo))) & (kTag - 1); }
  /* Twice the centroid, lane 0 cleared. */
  __m128 centroid2() const {
    return _mm_and_ps(_mm_add_ps(lo, hi), _mm_castsi128_ps(_mm_setr_epi32(0, -1, -1, -1)));
  }
};

inline float lane(__m128 v, int i) {
  alignas(16) float f[4];
  _mm_store_ps(f, v);
  return f[i];
}

struct Box4 {
  __m128 lo = _mm_set1_ps(std::numeric_limits<float>::infinity());
  __m128 hi = _mm_set1_ps(-std::numeric_limits<float>::infinity());

  void grow(__m128 l, __m128 h) { lo = _mm_min_ps(lo, l), hi = _mm_max_ps(hi, h); }
  void grow(const Box4& b) { grow(b.lo, b.hi); }
  Aabb aabb() const {
    return {{lane(lo, 1), lane(lo, 2), lane(lo, 3)}, {lane(hi, 1), lane(hi, 2), lane(hi, 3)}};
  }
  float half_area() const {
    const __m128 e = _mm_sub_ps(hi, lo);  // lanes 1..3: x, y, z
    const float x = lane(e, 1), y = lane(e, 2), z = lane(e, 3);
    return x * y + y * z + z * x;
  }
};

struct Bin {
  Box4 box;
  uint32_t count = 0;
};

/* Lanes are (unused, x, y, z) for boxes here: see PrimRef, whose lane 0 holds the index. */
struct BinnedSplitter {
  std::vector<PrimRef> refs;
  uint32_t bins;

  Aabb bounds(uint32_t begin, uint32_t end) const {
    Box4 box;
    for (uint32_t i = begin; i < end; ++i) box.grow(refs[i].lo, refs[i].hi);
    return box.aabb();
  }
  std::vector<uint32_t> prim_ids() const {
    std::vector<uint32_t> ids(refs.size());
    for (std::size_t i = 0; i < refs.size(); ++i) ids[i] = refs[i].id();
    return ids;
  }

  uint32_t split(uint32_t begin, uint32_t end, bool median) {
    Box4 cbox;
    for (uint32_t i = begin; i < end; ++i) {
      const __m128 c = refs[i].centroid2();
      cbox.grow(c, c);
    }
    if (!median) {
      if (const uint32_t mid = best_binned_split(begin, end, cbox); mid != begin) return mid;
    }
    const int axis = cbox.aabb().longest_axis() + 1;
    const uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(refs.begin() + begin, refs.begin() + mid, refs.begin() + end,
                     [axis](const PrimRef& a, const PrimRef& b) {
                       const float ca = lane(a.centroid2(), axis), cb = lane(b.centroid2(), axis);
                       return ca < cb || (ca == cb && a.id() < b.id());
                     });
    return mid;
  }

  /* Partitions at the cheapest bin boundary and returns mid, or begin if no axis has extent. */
  uint32_t best_binned_split(uint32_t begin, uint32_t end, const Box4& cbox) {
    alignas(16) float scale[4];
    _mm_store_ps(scale, _mm_div_ps(_mm_set1_ps(float(bins)), _mm_sub_ps(cbox.hi, cbox.lo)));
    bool usable[4] = {false};
    for (int a = 1; a < 4; ++a) {
      usable[a] = lane(cbox.hi, a) > lane(cbox.lo, a) && std::isfinite(scale[a]);
      if (!usable[a]) scale[a] = 0;  // every primitive in bin 0: no split is considered
    }
    const __m128 lo = cbox.lo, s = _mm_load_ps(scale), last = _mm_set1_ps(float(bins - 1));
    Bin bin[4][BvhConfig::kMaxBins];
    for (uint32_t i = begin; i < end; ++i) {
      const PrimRef& r = refs[i];
      alignas(16) int32_t k[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(k), bin_of(r.centroid2(), lo, s, last));
      for (int a = 1; a < 4; ++a) {
        bin[a][k[a]].box.grow(r.lo, r.hi);
        ++bin[a][k[a]].count;
      }
    }
    float best_cost = std::numeric_limits<float>::infinity();
    int best_axis = -1;
    uint32_t best_bin = 0;
    for (int a = 1; a < 4; ++a) {
      if (!usable[a]) continue;
      float right_cost[BvhConfig::kMaxBins];  // A_R n_R for a split before bin k
      Box4 right;
      uint32_t right_count = 0;
      for (uint32_t k = bins - 1; k > 0; --k) {
        right.grow(bin[a][k].box);
        right_count += bin[a][k].count;
        right_cost[k] = right_count == 0 ? 0 : right.half_area() * float(right_count);
      }
      Box4 left;
      uint32_t left_count = 0;
      for (uint32_t k = 1; k < bins; ++k) {
        left.grow(bin[a][k - 1].box);
        left_count += bin[a][k - 1].count;
        if (left_count == 0 || left_count == end - begin) continue;
        const float cost = left.half_area() * float(left_count) + right_cost[k];
        if (cost < best_cost) best_cost = cost, best_axis = a, best_bin = k;
      }
    }
    if (best_axis < 0) return begin;
    const auto it = std::partition(refs.begin() + begin, refs.begin() + end, [&](const PrimRef& p) {
      alignas(16) int32_t k[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(k), bin_of(p.centroid2(), lo, s, last));
      return uint32_t(k[best_axis]) < best_bin;
    });
    return uint32_t(it - refs.begin());
  }

  /* Each lane's bin, min(bins - 1, (c - lo) * scale) truncated. */
  static __m128i bin_of(__m128 c, __m128 lo, __m128 scale, __m128 last) {
    return _mm_cvttps_epi32(_mm_min_ps(_mm_mul_ps(_mm_sub_ps(c, lo), scale), last));
  }
};

}  // namespace

Bvh build_sah_binned(std::span<const Aabb> boxes, const BvhConfig& config) {
  BinnedSplitter splitter{std::vector<PrimRef>(boxes.size()),
                          std::clamp(config.bins, BvhConfig::kMinBins, BvhConfig::kMaxBins)};
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Aabb& b = boxes[i];
    const __m128 id = _mm_castsi128_ps(_mm_cvtsi32_si128(int(uint32_t(i) | PrimRef::kTag)));
    splitter.refs[i] = {_mm_move_ss(_mm_setr_ps(0, b.lo.x, b.lo.y, b.lo.z), id),
                        _mm_setr_ps(0, b.hi.x, b.hi.y, b.hi.z)};
  }
  return build_top_down(uint32_t(boxes.size()), config, splitter);
}

}  // namespace bvhlab
