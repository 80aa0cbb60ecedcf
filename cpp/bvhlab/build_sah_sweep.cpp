// Full sweep SAH: the primitives are sorted by centroid on each axis once, up front; at each node
// every split of each axis' order is evaluated exactly (a right-to-left sweep of the suffix
// boxes' areas, then a left-to-right one), and after the cheapest is taken the other two orders
// are partitioned stably, so all three stay sorted within every node: the exact SAH sweep that
// binning approximates (Wald 2007, section 2), O(N log N) over a balanced tree.
// Below kMedianDepth a node is split at the object median of its longest centroid axis.

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

#include "bvh_top_down.h"

namespace bvhlab {

namespace {

struct SweepSplitter {
  std::span<const Aabb> boxes;
  std::span<const Vec3> centroids;
  std::array<std::vector<uint32_t>, 3> orders;  // orders[0] is the build's order
  std::vector<float> right_cost;                // A_R n_R for a split before position i
  std::vector<uint8_t> on_left;                 // by primitive
  std::vector<uint32_t> scratch;

  Aabb bounds(uint32_t begin, uint32_t end) const {
    return range_box(boxes, std::span(orders[0]).subspan(begin, end - begin));
  }
  std::vector<uint32_t> prim_ids() const { return orders[0]; }

  uint32_t split(uint32_t begin, uint32_t end, bool median) {
    int best_axis = 0;
    uint32_t best_mid = begin + (end - begin) / 2;
    if (median) {
      float longest = -1;
      for (int a = 0; a < 3; ++a) {
        const float extent = centroids[orders[a][end - 1]][a] - centroids[orders[a][begin]][a];
        if (extent > longest) longest = extent, best_axis = a;
      }
    } else {
      float best_cost = std::numeric_limits<float>::infinity();
      for (int a = 0; a < 3; ++a) {
        const std::vector<uint32_t>& o = orders[a];
        Aabb right = Aabb::empty();
        for (uint32_t i = end - 1; i > begin; --i) {
          right = merge(right, boxes[o[i]]);
          right_cost[i] = right.half_area() * float(end - i);
        }
        Aabb left = Aabb::empty();
        for (uint32_t i = begin + 1; i < end; ++i) {
          left = merge(left, boxes[o[i - 1]]);
          const float cost = left.half_area() * float(i - begin) + right_cost[i];
          if (cost < best_cost) best_cost = cost, best_axis = a, best_mid = i;
        }
      }
    }
    for (uint32_t i = begin; i < end; ++i) on_left[orders[best_axis][i]] = i < best_mid;
    for (int a = 0; a < 3; ++a)
      if (a != best_axis) stable_partition(orders[a], begin, end);
    return best_mid;
  }

  void stable_partition(std::vector<uint32_t>& o, uint32_t begin, uint32_t end) {
    uint32_t left = begin, right = 0;
    for (uint32_t i = begin; i < end; ++i) {
      if (on_left[o[i]] != 0) {
        o[left++] = o[i];
      } else {
        scratch[right++] = o[i];
      }
    }
    std::copy(scratch.begin(), scratch.begin() + right, o.begin() + left);
  }
};

}  // namespace

Bvh build_sah_sweep(std::span<const Aabb> boxes, const BvhConfig& config) {
  const std::size_t n = boxes.size();
  std::vector<Vec3> centroids(n);
  std::transform(boxes.begin(), boxes.end(), centroids.begin(), centroid);
  SweepSplitter splitter{boxes,
                         centroids,
                         {},
                         std::vector<float>(n),
                         std::vector<uint8_t>(n),
                         std::vector<uint32_t>(n)};
  for (int a = 0; a < 3; ++a) {
    std::vector<uint32_t>& o = splitter.orders[a];
    o.resize(n);
    std::iota(o.begin(), o.end(), 0u);
    std::sort(o.begin(), o.end(), [&](uint32_t p, uint32_t q) {
      const float cp = centroids[p][a], cq = centroids[q][a];
      return cp < cq || (cp == cq && p < q);
    });
  }
  return build_top_down(uint32_t(n), config, splitter);
}

}  // namespace bvhlab
