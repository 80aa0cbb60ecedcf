// Binned SAH (Wald 2007, "On fast Construction of SAH-based Bounding Volume Hierarchies"): each
// node's primitives go into config.bins equal bins of their centroids' extent on each axis
// (bins.h); the SAH is evaluated only at the bins' boundaries, and the cheapest of the three axes
// is taken. The primitives' boxes are partitioned in place with their indices (Wald's "primitive
// references"), so each node reads its run sequentially, and one pass bins all three axes, in SSE
// lanes. Where no axis has an extent (all centroids equal), or below kMedianDepth, a node is split
// at the object median of its centroids' longest axis.

#include <algorithm>
#include <optional>

#include "bvhlab/bvh/bins.h"
#include "bvhlab/bvh/bvh_top_down.h"
#include "bvhlab/bvh/prim_ref.h"

namespace bvhlab {

namespace {

/* Lanes are (unused, x, y, z) for boxes here: see PrimRef, whose lane 0 holds the index. */
struct BinnedSplitter {
  std::vector<PrimRef> refs;
  uint32_t bins;

  Aabb bounds(uint32_t begin, uint32_t end) const {
    Box4 box;
    for (uint32_t i = begin; i < end; ++i) box.grow(refs[i].lo, refs[i].hi);
    return box.aabb();
  }
  Aabb bounds(int /*threads*/) const { return bounds(0, uint32_t(refs.size())); }
  uint32_t id(std::size_t i) const { return refs[i].id(); }

  /* On one thread whatever `threads` says: only the subtrees are built on several. */
  Split split(uint32_t begin, uint32_t end, bool median, int /*threads*/) {
    const std::span<PrimRef> run(refs.data() + begin, end - begin);
    const Box4 cbox = centroid2_box(run);
    if (!median) {
      CentroidBins grid(cbox, bins);
      grid.add(run);
      if (const std::optional<BinnedSplit> s = grid.cheapest(end - begin)) {
        std::partition(run.begin(), run.end(),
                       [&](const PrimRef& r) { return grid.is_left(r, *s) != 0; });
        return {begin + s->left_count, s->left.aabb(), s->right.aabb()};
      }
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
};

}  // namespace

Bvh build_sah_binned(std::span<const Aabb> boxes, const BvhConfig& config) {
  BinnedSplitter splitter{std::vector<PrimRef>(boxes.size()),
                          std::clamp(config.bins, BvhConfig::kMinBins, BvhConfig::kMaxBins)};
  for (std::size_t i = 0; i < boxes.size(); ++i) splitter.refs[i] = PrimRef(boxes[i], uint32_t(i));
  return build_top_down(uint32_t(boxes.size()), config, splitter);
}

}  // namespace bvhlab
