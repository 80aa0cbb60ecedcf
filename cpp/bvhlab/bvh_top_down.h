#pragma once
// What the builders of bvh.h share: centroids, range boxes, and the top-down driver of the two
// SAH builders.

#include <algorithm>
#include <span>
#include <vector>

#include "bvh.h"

namespace bvhlab {

inline Vec3 centroid(const Aabb& b) {
  return 0.5f * (b.lo + b.hi);
}

inline Aabb range_box(std::span<const Aabb> boxes, std::span<const uint32_t> ids) {
  Aabb box = Aabb::empty();
  for (const uint32_t i : ids) box = merge(box, boxes[i]);
  return box;
}

/* Top-down construction over the splitter's order of the primitives: `splitter.bounds(begin,
   end)` is the box of order[begin, end), `splitter.split(begin, end, median)` reorders it so that
   [begin, mid) is the left child and returns mid, begin < mid < end (with `median` it must split
   at the object median, which bounds the depth by kBvhMaxDepth), and `splitter.prim_ids()` is
   the final order. A node of at most max_leaf_size primitives is a leaf. Children are laid out
   side by side in depth-first order, left subtree first. */
template <class Splitter>
Bvh build_top_down(uint32_t n, const BvhConfig& config, Splitter& splitter) {
  Bvh bvh;
  if (n == 0) return bvh;
  bvh.nodes.reserve(2 * std::size_t{n} - 1);
  bvh.nodes.push_back({});
  struct Task {
    uint32_t node, begin, end;
    int depth;
  };
  std::vector<Task> tasks{{0, 0, n, 0}};
  while (!tasks.empty()) {
    const Task t = tasks.back();
    tasks.pop_back();
    const uint32_t count = t.end - t.begin;
    const Aabb box = splitter.bounds(t.begin, t.end);
    bvh.nodes[t.node] = {box, t.begin, count};
    if (count <= std::max(config.max_leaf_size, 1u)) continue;
    const uint32_t mid = splitter.split(t.begin, t.end, t.depth >= kMedianDepth);
    const uint32_t child = uint32_t(bvh.nodes.size());
    bvh.nodes[t.node] = {box, child, 0};
    bvh.nodes.resize(bvh.nodes.size() + 2);
    tasks.push_back({child + 1, mid, t.end, t.depth + 1});
    tasks.push_back({child, t.begin, mid, t.depth + 1});
  }
  bvh.prim_ids = splitter.prim_ids();
  return bvh;
}

}  // namespace bvhlab
