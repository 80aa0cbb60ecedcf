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

/* Top-down construction over the splitter's order of the primitives: `splitter.bounds(threads)`
   is the box of them all, `splitter.split(begin, end, median, threads)` reorders order[begin,
   end) so that [begin, mid) is the left child and returns the Split, begin < mid < end (with
   `median` it must split at the object median, which bounds the depth by kBvhMaxDepth; `threads`
   it may use, the same split on any count), and `splitter.id(i)` is the primitive at position i
   of the final order. A node of at most max_leaf_size primitives is a leaf. Children are laid out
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

/* Writes the subtree of `root` in depth-first order: its root at nodes[at], its descendants from
   nodes[next] on, on `threads` threads; returns one past its last descendant. A subtree of s
   primitives has at most 2s - 1 nodes, so the two subtrees built at once each have room of their
   own in the one array, the left's descendants first, and no thread allocates nodes: at 10^6 on two
   threads, builds whose threads faulted in fresh pages for their nodes took up to 1.9x as long.
   The right's descendants are then moved down against the left's: the one thread's layout. */
template <class Splitter>
uint32_t subtree(const Task& root, uint32_t at, uint32_t next, std::span<BvhNode> nodes,
                 const BvhConfig& config, Splitter& splitter, int threads) {
  const uint32_t leaf_size = std::max(config.max_leaf_size, 1u);
  const uint32_t size = root.end - root.begin;
  if (threads > 1 && size > std::max(leaf_size, kParallelGrain)) {
    const Split s = splitter.split(root.begin, root.end, root.depth >= kMedianDepth, threads);
    nodes[at] = {root.box, next, 0};
    const uint32_t left = next, right = next + 1;
    // After the left child's room: at most 2 (mid - begin) - 2 descendants from left + 2.
    const uint32_t right_from = left + 2 * (s.mid - root.begin);
    uint32_t left_end = 0, right_end = 0;
    run_both(
        [&] {
          left_end = subtree({root.begin, s.mid, root.depth + 1, s.left}, left, left + 2, nodes,
                             config, splitter, threads / 2);
        },
        [&] {
          right_end = subtree({s.mid, root.end, root.depth + 1, s.right}, right, right_from, nodes,
                              config, splitter, threads - threads / 2);
        });
    // Every child index in the right subtree points at or after right_from, so each moves by
    // the same amount; leaves index primitives and stay.
    const uint32_t shift = right_from - left_end;
    const auto moved = [shift](BvhNode node) {
      if (!node.is_leaf()) node.first -= shift;
      return node;
    };
    nodes[right] = moved(nodes[right]);
    for (uint32_t i = right_from; i < right_end; ++i) nodes[i - shift] = moved(nodes[i]);
    return right_end - shift;
  }
  std::vector<std::pair<uint32_t, Task>> tasks{{at, root}};
  while (!tasks.empty()) {
    const auto [place, t] = tasks.back();
    tasks.pop_back();
    const uint32_t count = t.end - t.begin;
    nodes[place] = {t.box, t.begin, count};
    if (count <= leaf_size) continue;
    const Split s = splitter.split(t.begin, t.end, t.depth >= kMedianDepth, 1);
    nodes[place] = {t.box, next, 0};
    tasks.push_back({next + 1, {s.mid, t.end, t.depth + 1, s.right}});
    tasks.push_back({next, {t.begin, s.mid, t.depth + 1, s.left}});
    next += 2;
  }
  return next;
}

}  // namespace top_down_detail

template <class Splitter>
Bvh build_top_down(uint32_t n, const BvhConfig& config, Splitter& splitter) {
  Bvh bvh;
  if (n == 0) return bvh;
  const int threads = std::max(config.threads, 1);
  // Room for the most nodes n primitives can need; pages never touched cost nothing (where
  // freed pages are not kept: page_pool.h). On several threads the pages where a right subtree
  // was first written stay resident after it moved down: about 8 MiB at 10^6, within the two
  // nodes a primitive that the memory estimates allow.
  bvh.nodes.resize(2 * std::size_t{n} - 1);
  const uint32_t end = top_down_detail::subtree({0, n, 0, splitter.bounds(threads)}, 0, 1,
                                                bvh.nodes, config, splitter, threads);
  bvh.nodes.resize(end);
  bvh.prim_ids.resize(n);
  parallel_for(n, threads, [&](std::size_t i) { bvh.prim_ids[i] = splitter.id(i); });
  return bvh;
}

}  // namespace bvhlab
