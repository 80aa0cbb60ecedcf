#pragma once
// A node's centroid bins (Wald 2007, "On fast Construction of SAH-based Bounding Volume
// Hierarchies"): equal bins of the centroids' extent on each axis (8 to BvhConfig::kMaxBins), each
// with its primitives' box and count, and the cheapest split at a boundary between bins, from one
// sweep over the bins each way. Lanes 1 to 3 are x, y, z, as in PrimRef.

#include <immintrin.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/bvh/prim_ref.h"

namespace bvhlab {

struct Bin {
  Box4 box;
  uint32_t count = 0;
};

/* A split between bins: [0, bin) of `axis` (1 to 3) go left, left_count primitives. */
struct BinnedSplit {
  int axis;
  uint32_t bin, left_count;
  Box4 left, right;
};

struct CentroidBins {
  /* Bins over the box of the node's doubled centroids (PrimRef::centroid2): an axis without
     extent puts every primitive in its bin 0, so no split of it is considered. */
  CentroidBins(const Box4& centroids2, uint32_t bins) : bins(bins), lo(centroids2.lo) {
    alignas(16) float s[4];
    _mm_store_ps(s, _mm_div_ps(_mm_set1_ps(float(bins)), _mm_sub_ps(centroids2.hi, lo)));
    for (int a = 1; a < 4; ++a) {
      usable[a] = lane(centroids2.hi, a) > lane(lo, a) && std::isfinite(s[a]);
      if (!usable[a]) s[a] = 0;
    }
    scale = _mm_load_ps(s);
    last = _mm_set1_ps(float(bins - 1));
  }

  /* Each lane's bin of a doubled centroid, min(bins - 1, (c - lo) * scale) truncated: monotonic
     in c, so a run sorted by centroid on an axis is split by bin as by position. */
  __m128i index(__m128 c2) const {
    return _mm_cvttps_epi32(_mm_min_ps(_mm_mul_ps(_mm_sub_ps(c2, lo), scale), last));
  }
  void add(const PrimRef& r) {
    alignas(16) int32_t k[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(k), index(r.centroid2()));
    for (int a = 1; a < 4; ++a) {
      bin[a][k[a]].box.grow(r.lo, r.hi);
      ++bin[a][k[a]].count;
    }
  }
  void add(std::span<const PrimRef> run) {
    for (const PrimRef& r : run) add(r);
  }
  /* 1 if r goes to the left child of split s, else 0. */
  uint32_t is_left(const PrimRef& r, const BinnedSplit& s) const {
    alignas(16) int32_t k[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(k), index(r.centroid2()));
    return uint32_t(k[s.axis]) < s.bin;
  }
  /* How many of these bins' primitives go to the left child of split s. */
  uint32_t left_count(const BinnedSplit& s) const {
    uint32_t count = 0;
    for (uint32_t k = 0; k < s.bin; ++k) count += bin[s.axis][k].count;
    return count;
  }
  /* The bins of another part of the same node, over the same grid. */
  void add(const CentroidBins& other) {
    for (int a = 1; a < 4; ++a) {
      for (uint32_t k = 0; k < bins; ++k) {
        bin[a][k].box.grow(other.bin[a][k].box);
        bin[a][k].count += other.bin[a][k].count;
      }
    }
  }

  /* The cheapest split of `count` primitives at a bin boundary by the SAH (A_L n_L + A_R n_R),
     an exact tie to the lower axis and bin; none if no axis has extent. */
  std::optional<BinnedSplit> cheapest(uint32_t count) const {
    float best_cost = std::numeric_limits<float>::infinity();
    int best_axis = -1;
    uint32_t best_bin = 0, best_left = 0;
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
        if (left_count == 0 || left_count == count) continue;
        const float cost = left.half_area() * float(left_count) + right_cost[k];
        if (cost < best_cost) best_cost = cost, best_axis = a, best_bin = k, best_left = left_count;
      }
    }
    if (best_axis < 0) return std::nullopt;
    BinnedSplit s{best_axis, best_bin, best_left, {}, {}};
    for (uint32_t k = 0; k < bins; ++k)
      (k < best_bin ? s.left : s.right).grow(bin[best_axis][k].box);
    return s;
  }

  uint32_t bins;
  __m128 lo, scale, last;
  std::array<bool, 4> usable{};
  Bin bin[4][BvhConfig::kMaxBins];
};

/* The box of a run's doubled centroids. */
inline Box4 centroid2_box(std::span<const PrimRef> run) {
  Box4 box;
  for (const PrimRef& r : run) {
    const __m128 c = r.centroid2();
    box.grow(c, c);
  }
  return box;
}

}  // namespace bvhlab
