// Binned SAH (Wald 2007, "On fast Construction of SAH-based Bounding Volume Hierarchies"): each
// node's primitives go into config.bins equal bins of their centroids' extent on each axis; the
// SAH is evaluated only at the bins' boundaries, from one sweep over the bins each way, and the
// cheapest of the three axes is taken. The primitives' boxes are partitioned in place with
// their indices (Wald's "primitive references"), so each node reads its run sequentially, and
// one pass bins all three axes, in SSE lanes. Where no axis has an extent (all centroids equal), or
// below kMedianDepth, a node is split at the object median of its centroids' longest axis.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "bvhlab/bvh/bvh_top_down.h"
#include "bvhlab/bvh/prim_ref.h"

namespace bvhlab {

namespace {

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

  /* On one thread whatever `threads` says: only the subtrees are built on several. */
  Split split(uint32_t begin, uint32_t end, bool median, int /*threads*/) {
    Box4 cbox;
    for (uint32_t i = begin; i < end; ++i) {
      const __m128 c = refs[i].centroid2();
      cbox.grow(c, c);
    }
    if (!median) {
      if (const std::optional<Split> s = best_binned_split(begin, end, cbox)) return *s;
    }
    const int axis = cbox.aabb().longest_axis() + 1;
    const uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(refs.begin() + begin, refs.begin() + mid, refs.begin() + end,
                     [axis](const PrimRef& a, const PrimRef& b) {
                       const float ca = lane(a.centroid2(), axis), cb = lane(b.centroid2(), axis);
                       return ca < cb || (ca == cb && a.id() < b.id());
                     });
    return {mid, bounds(begin, mid), bounds(mid, end)};
  }

  /* Partitions at the cheapest bin boundary, the children's boxes the unions of their bins'; none
     if no axis has extent. */
  std::optional<Split> best_binned_split(uint32_t begin, uint32_t end, const Box4& cbox) {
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
    if (best_axis < 0) return std::nullopt;
    Box4 left, right;
    for (uint32_t k = 0; k < bins; ++k) (k < best_bin ? left : right).grow(bin[best_axis][k].box);
    const auto it = std::partition(refs.begin() + begin, refs.begin() + end, [&](const PrimRef& p) {
      alignas(16) int32_t k[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(k), bin_of(p.centroid2(), lo, s, last));
      return uint32_t(k[best_axis]) < best_bin;
    });
    return Split{uint32_t(it - refs.begin()), left.aabb(), right.aabb()};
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
  for (std::size_t i = 0; i < boxes.size(); ++i) splitter.refs[i] = PrimRef(boxes[i], uint32_t(i));
  return build_top_down(uint32_t(boxes.size()), config, splitter);
}

}  // namespace bvhlab
