#include "bvhlab/bvh/wide/wide_bvh.h"

#include <limits>

namespace bvhlab {

WideBvh collapse_to_wide(const Bvh& bvh) {
  WideBvh wide{{}, bvh.prim_ids};
  if (bvh.nodes.empty()) return wide;
  struct Task {
    uint32_t binary, wide;
  };
  std::vector<Task> tasks{{0, 0}};
  wide.nodes.emplace_back();
  while (!tasks.empty()) {
    const Task t = tasks.back();
    tasks.pop_back();
    const BvhNode& root = bvh.nodes[t.binary];
    uint32_t children[kWidth];
    int n = 0;
    if (root.is_leaf()) {
      children[n++] = t.binary;
    } else {
      children[n++] = root.first;
      children[n++] = root.first + 1;
    }
    while (n < kWidth) {
      int widest = -1;
      for (int i = 0; i < n; ++i) {
        const BvhNode& c = bvh.nodes[children[i]];
        if (!c.is_leaf() &&
            (widest < 0 || c.box.half_area() > bvh.nodes[children[widest]].box.half_area()))
          widest = i;
      }
      if (widest < 0) break;
      const uint32_t first = bvh.nodes[children[widest]].first;
      children[widest] = first;
      children[n++] = first + 1;
    }
    WideNode node;
    constexpr float inf = std::numeric_limits<float>::infinity();
    for (int lane = 0; lane < kWidth; ++lane) {
      for (int row = 0; row < 6; ++row) node.bounds[row][lane] = row < 3 ? inf : -inf;
      node.ref[lane] = WideNode::kEmptyLane;
      node.count[lane] = 0;
    }
    for (int lane = 0; lane < n; ++lane) {
      const BvhNode& c = bvh.nodes[children[lane]];
      for (int a = 0; a < 3; ++a) {
        node.bounds[a][lane] = c.box.lo[a];
        node.bounds[a + 3][lane] = c.box.hi[a];
      }
      if (c.is_leaf()) {
        node.ref[lane] = c.first;
        node.count[lane] = c.count;
      } else {
        node.ref[lane] = uint32_t(wide.nodes.size());
        tasks.push_back({children[lane], node.ref[lane]});
        wide.nodes.emplace_back();
      }
    }
    wide.nodes[t.wide] = node;
  }
  return wide;
}

}  // namespace bvhlab
