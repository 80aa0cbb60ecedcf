// Full sweep SAH: the primitives are sorted by centroid on each axis once, up front; at each node
// every split of each axis' order is evaluated exactly (a right-to-left sweep of the suffix
// boxes' areas, then a left-to-right one), and after the cheapest is taken the other two orders
// are partitioned stably, so all three stay sorted within every node: the exact SAH sweep that
// binning approximates (Wald 2007, section 2), O(N log N) over a balanced tree. Each order holds
// the primitives' references themselves (prim_ref.h), not indices, so that every sweep and
// partition reads memory in order. Below kMedianDepth a node is split at the object median of its
// longest centroid axis.

#include <array>
#include <bit>
#include <cstring>
#include <limits>
#include <utility>

#include "bvhlab/bvh/bvh_top_down.h"
#include "bvhlab/bvh/prim_ref.h"
#include "bvhlab/util/buffer.h"

namespace bvhlab {

namespace {

/* A float's bits as an unsigned key in the float's order (-0 taken as +0). */
uint32_t sortable(float f) {
  const uint32_t u = std::bit_cast<uint32_t>(f + 0.0f);
  return (u & 0x80000000u) != 0 ? ~u : u | 0x80000000u;
}

/* The references of `boxes` by centroid on `axis` (0 to 2), ties in index order: an LSD radix
   sort of (key, index) pairs, 11 bits of the key a pass, every pass's counts taken in one read,
   in the two buffers given. */
Buffer<PrimRef> sorted_by(std::span<const Aabb> boxes, int axis, Buffer<uint64_t>& a,
                          Buffer<uint64_t>& b) {
  constexpr int kBits = 11, kPasses = 3, kDigits = 1 << kBits;
  const std::size_t n = boxes.size();
  std::vector<std::array<std::size_t, kDigits>> start(kPasses);
  for (std::size_t i = 0; i < n; ++i) {
    const uint32_t key = sortable(boxes[i].lo[axis] + boxes[i].hi[axis]);
    a[i] = uint64_t(key) << 32 | i;
    for (int p = 0; p < kPasses; ++p) ++start[p][(key >> (p * kBits)) & (kDigits - 1)];
  }
  for (int p = 0; p < kPasses; ++p) {
    std::size_t sum = 0;
    for (std::size_t& s : start[p]) sum += std::exchange(s, sum);
    const int shift = 32 + p * kBits;
    for (std::size_t i = 0; i < n; ++i) b[start[p][(a[i] >> shift) & (kDigits - 1)]++] = a[i];
    a.swap(b);
  }
  Buffer<PrimRef> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const uint32_t id = uint32_t(a[i]);
    out[i] = PrimRef(boxes[id], id);
  }
  return out;
}

struct SweepSplitter {
  std::array<Buffer<PrimRef>, 3> orders;    // orders[0] is the build's order
  std::array<Buffer<float>, 3> right_cost;  // A_R n_R per axis for a split before position i
  Buffer<uint8_t> on_left;                  // by primitive
  Buffer<PrimRef> scratch;

  Aabb bounds(uint32_t begin, uint32_t end) const {
    Box4 box;
    for (uint32_t i = begin; i < end; ++i) box.grow(orders[0][i]);
    return box.aabb();
  }
  std::vector<uint32_t> prim_ids() const {
    std::vector<uint32_t> ids(orders[0].size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = orders[0][i].id();
    return ids;
  }

  Split split(uint32_t begin, uint32_t end, bool median) {
    int best_axis = 0;
    uint32_t best_mid = begin + (end - begin) / 2;
    if (median) {
      float longest = -1;
      for (int a = 0; a < 3; ++a) {
        const float extent =
            lane(orders[a][end - 1].centroid2(), a + 1) - lane(orders[a][begin].centroid2(), a + 1);
        if (extent > longest) longest = extent, best_axis = a;
      }
    } else {
      // The three axes' sweeps side by side: three independent chains of box growth.
      Box4 suffix[3];
      for (uint32_t i = end - 1; i > begin; --i) {
        const float count = float(end - i);
        for (int a = 0; a < 3; ++a) {
          suffix[a].grow(orders[a][i]);
          right_cost[a][i] = suffix[a].half_area() * count;
        }
      }
      // The cheapest split; an exact tie goes to the lower axis, then to the earlier position.
      float best_cost[3];
      uint32_t mid[3] = {best_mid, best_mid, best_mid};
      Box4 prefix[3];
      for (int a = 0; a < 3; ++a) best_cost[a] = std::numeric_limits<float>::infinity();
      for (uint32_t i = begin + 1; i < end; ++i) {
        const float count = float(i - begin);
        for (int a = 0; a < 3; ++a) {
          prefix[a].grow(orders[a][i - 1]);
          const float cost = prefix[a].half_area() * count + right_cost[a][i];
          if (cost < best_cost[a]) best_cost[a] = cost, mid[a] = i;
        }
      }
      for (int a = 1; a < 3; ++a)
        if (best_cost[a] < best_cost[best_axis]) best_axis = a;
      best_mid = mid[best_axis];
    }
    // The best axis is split already, being sorted; the children's boxes come from its halves.
    const Buffer<PrimRef>& o = orders[best_axis];
    Box4 left, right;
    for (uint32_t i = begin; i < best_mid; ++i) on_left[o[i].id()] = 1, left.grow(o[i]);
    for (uint32_t i = best_mid; i < end; ++i) on_left[o[i].id()] = 0, right.grow(o[i]);
    for (int a = 0; a < 3; ++a)
      if (a != best_axis) stable_partition(orders[a], begin, end);
    return {best_mid, left.aabb(), right.aabb()};
  }

  /* Without a branch on the side, which is as unpredictable as a coin: each reference is
     written to both places and only one cursor moves. o[left] is free to overwrite, as left <= i.
     The scratch of [begin, end) is its own, for a subtree built on another thread.
   */
  void stable_partition(Buffer<PrimRef>& o, uint32_t begin, uint32_t end) {
    uint32_t left = begin, right = 0;
    for (uint32_t i = begin; i < end; ++i) {
      const PrimRef r = o[i];
      const uint32_t is_left = on_left[r.id()];
      o[left] = r;
      scratch[begin + right] = r;
      left += is_left;
      right += 1 - is_left;
    }
    std::memcpy(o.data() + left, scratch.data() + begin, sizeof(PrimRef) * right);
  }
};

}  // namespace

Bvh build_sah_sweep(std::span<const Aabb> boxes, const BvhConfig& config) {
  const std::size_t n = boxes.size();
  SweepSplitter splitter{{},
                         {Buffer<float>(n), Buffer<float>(n), Buffer<float>(n)},
                         Buffer<uint8_t>(n),
                         Buffer<PrimRef>(n)};
  {
    Buffer<uint64_t> a(n), b(n);
    for (int axis = 0; axis < 3; ++axis) splitter.orders[axis] = sorted_by(boxes, axis, a, b);
  }
  return build_top_down(uint32_t(n), config, splitter);
}

}  // namespace bvhlab
