// The homework tree as a Bvh: the homework builder's own tree, converted, timed as one build.
//
// The homework: "Find the smallest k such that 2^k >= N; partition the objects so that the first
// 2^(k-1) are in the left portion of the array, according to their smaller x coordinate. Do the
// same for the two partitions, except use the smaller y coordinate, and repeat this process,
// cycling through the three coordinates, until the partition sizes reach 1." Its partitioning is
// quickselect, switching to insertion sort "when the chunk size got down to 8": build_homework
// with its default BuildConfig (cutoff 8, one thread) is exactly that.

#include <vector>

#include "bvhlab/bvh/homework_bvh.h"
#include "bvhlab/homework/build.h"

namespace bvhlab {

Bvh bvh_of_complete_tree(std::span<const Node> nodes, std::span<const Aabb> boxes) {
  Bvh bvh;
  const uint32_t n = uint32_t(nodes.size());
  if (n == 0) return bvh;
  bvh.prim_ids.reserve(n);
  for (const Node& node : nodes) bvh.prim_ids.push_back(node.prim());
  bvh.nodes.reserve(2 * std::size_t{n} - 1);
  bvh.nodes.resize(1);
  struct Task {
    uint32_t node, first, n;  // Bvh node `node` is the subtree over leaves [first, first + n)
  };
  std::vector<Task> tasks{{0, 0, n}};
  while (!tasks.empty()) {
    const Task t = tasks.back();
    tasks.pop_back();
    if (t.n == 1) {
      bvh.nodes[t.node] = {boxes[bvh.prim_ids[t.first]], t.first, 1};
      continue;
    }
    const uint32_t child = uint32_t(bvh.nodes.size()), left = left_size(t.n);
    bvh.nodes[t.node] = {nodes[root_of(t.first, t.n)].box, child, 0};
    bvh.nodes.resize(child + 2);
    tasks.push_back({child + 1, t.first + left, t.n - left});
    tasks.push_back({child, t.first, left});
  }
  return bvh;
}

Bvh build_homework_bvh(std::span<const Aabb> boxes, const BvhConfig&) {
  Buffer<Node> slots(boxes.size());
  fill_leaves(boxes, slots);
  build_homework(slots, BuildConfig{});
  return bvh_of_complete_tree(slots, boxes);
}

}  // namespace bvhlab
