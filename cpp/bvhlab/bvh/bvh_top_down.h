#pragma once
// What the builders of bvh.h share: centroids, range boxes, and the top-down driver of the SAH
// builders.

#include <algorithm>
#include <span>
#include <utility>
#include <vector>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/util/parallel.h"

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
   median, threads)` reorders it so that [begin, mid) is the left child and returns the Split,
   begin < mid < end (with `median` it must split at the object median, which bounds the depth by
   kBvhMaxDepth; `threads` it may use, the same split on any count), and `splitter.prim_ids()` is
   the final order. A node of at most max_leaf_size primitives is a leaf. Children are laid out
   side by side in depth-first order, left subtree first. On config.threads threads the two
   subtrees of a node are built at once, down to where there is a thread each: the splitter must
   then split disjoint ranges concurrently, and the tree is the one thread's, node for node. */
template <class Splitter>
Bvh build_top_down(uint32_t n, const BvhConfig& config, Splitter& splitter);

namespace top_down_detail {

struct Task {
  uint32_t begin, end;
  int depth;
  Aabb box;
};

/* Below this many primitives a subtree is built on the thread that reached it: another would
   cost more to start than the subtree to build. */
inline constexpr uint32_t kParallelGrain = 4096;

/* The subtree of `root` in depth-first order, its root first, on `threads` threads. */
template <class Splitter>
std::vector<BvhNode> subtree(const Task& root, const BvhConfig& config, Splitter& splitter,
                             int threads) {
  const uint32_t leaf_size = std::max(config.max_leaf_size, 1u);
  const uint32_t size = root.end - root.begin;
  if (threads > 1 && size > std::max(leaf_size, kParallelGrain)) {
    const Split s = splitter.split(root.begin, root.end, root.depth >= kMedianDepth, threads);
    std::vector<BvhNode> left, right;
    run_both(
        [&] {
          left =
              subtree({root.begin, s.mid, root.depth + 1, s.left}, config, splitter, threads / 2);
        },
        [&] {
          right = subtree({s.mid, root.end, root.depth + 1, s.right}, config, splitter,
                          threads - threads / 2);
        });
    // One thread's layout: the root, its two children, then the left child's descendants and
    // the right's, each in its own order. A child index of the left subtree moves by 2 (the root
    // and the right child come first), one of the right subtree by the left's size + 1.
    const auto moved = [](BvhNode node, uint32_t shift) {
      if (!node.is_leaf()) node.first += shift;
      return node;
    };
    const uint32_t left_shift = 2, right_shift = uint32_t(left.size()) + 1;
    std::vector<BvhNode> nodes{
        {root.box, 1, 0}, moved(left[0], left_shift), moved(right[0], right_shift)};
    nodes.reserve(1 + left.size() + right.size());
    for (std::size_t i = 1; i < left.size(); ++i) nodes.push_back(moved(left[i], left_shift));
    for (std::size_t i = 1; i < right.size(); ++i) nodes.push_back(moved(right[i], right_shift));
    return nodes;
  }
  std::vector<BvhNode> nodes;
  nodes.reserve(2 * std::size_t{size} - 1);  // at most; pages never touched cost nothing
  nodes.push_back({});
  std::vector<std::pair<uint32_t, Task>> tasks{{0, root}};
  while (!tasks.empty()) {
    const auto [at, t] = tasks.back();
    tasks.pop_back();
    const uint32_t count = t.end - t.begin;
    nodes[at] = {t.box, t.begin, count};
    if (count <= leaf_size) continue;
    const Split s = splitter.split(t.begin, t.end, t.depth >= kMedianDepth, 1);
    const uint32_t child = uint32_t(nodes.size());
    nodes[at] = {t.box, child, 0};
    nodes.resize(nodes.size() + 2);
    tasks.push_back({child + 1, {s.mid, t.end, t.depth + 1, s.right}});
    tasks.push_back({child, {t.begin, s.mid, t.depth + 1, s.left}});
  }
  return nodes;
}

}  // namespace top_down_detail

template <class Splitter>
Bvh build_top_down(uint32_t n, const BvhConfig& config, Splitter& splitter) {
  Bvh bvh;
  if (n == 0) return bvh;
  bvh.nodes = top_down_detail::subtree({0, n, 0, splitter.bounds(0, n)}, config, splitter,
                                       std::max(config.threads, 1));
  bvh.prim_ids = splitter.prim_ids();
  return bvh;
}

}  // namespace bvhlab
