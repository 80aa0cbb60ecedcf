#pragma once
// What the builders of bvh.h share: centroids, range boxes, and the top-down driver of the two
// SAH builders.

#include <algorithm>
#include <span>
#include <vector>

#include "bvhlab/bvh/bvh.h"

namespace bvhlab {

inline Vec3 centroid(const Aabb& b) {
  return 0.5f * (b.lo + b.hi);
}

inline Aabb range_box(std::span<const Aabb> boxes, std::span<const uint32_t> ids) {
  Aabb box = Aabb::empty();
  for (const uint32_t i : ids) box = merge(box, boxes[i]);
  return box;
}

/* A node's split: order[begin, mid) goes to the left child; the two children's boxes. */
struct Split {
  uint32_t mid;
  Aabb left, right;
};

/* Top-down construction over the splitter's order of the primitives: `splitter.bounds(begin,
   end)` is the box of order[begin, end) (asked for the root only), `splitter.split(begin, end,
   median)` reorders it so that [begin, mid) is the left child and returns the Split, begin < mid
   < end (with `median` it must split at the object median, which bounds the depth by
   kBvhMaxDepth), and `splitter.prim_ids()` is the final order. A node of at most max_leaf_size
   primitives is a leaf. Children are laid out side by side in depth-first order, left subtree
   first. */
template <class Splitter>
Bvh build_top_down(uint32_t n, const BvhConfig& config, Splitter& splitter) {
  Bvh bvh;
  if (n == 0) return bvh;
  bvh.nodes.reserve(2 * std::size_t{n} - 1);
  bvh.nodes.push_back({});
  struct Task {
    uint32_t node, begin, end;
    int depth;
    Aabb box;
  };
  std::vector<Task> tasks{{0, 0, n, 0, splitter.bounds(0, n)}};
  while (!tasks.empty()) {
    const Task t = tasks.back();
    tasks.pop_back();
    const uint32_t count = t.end - t.begin;
    bvh.nodes[t.node] = {t.box, t.begin, count};
    if (count <= std::max(config.max_leaf_size, 1u)) continue;
    const Split s = splitter.split(t.begin, t.end, t.depth >= kMedianDepth);
    const uint32_t child = uint32_t(bvh.nodes.size());
    bvh.nodes[t.node] = {t.box, child, 0};
    bvh.nodes.resize(bvh.nodes.size() + 2);
    tasks.push_back({child + 1, s.mid, t.end, t.depth + 1, s.right});
    tasks.push_back({child, t.begin, s.mid, t.depth + 1, s.left});
  }
  bvh.prim_ids = splitter.prim_ids();
  return bvh;
}

}  // namespace bvhlab
