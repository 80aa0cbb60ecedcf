// The homework's builder and its variants, which differ only in how a subarray is split.
//
// "Find the smallest k such that 2^k >= N; partition the objects so that the first 2^(k-1) are in
// the left portion of the array, according to their smaller x coordinate. Do the same for the two
// partitions, except use the smaller y coordinate, and repeat this process, cycling through the
// three coordinates, until the partition sizes reach 1." (The key: split_key.h.)

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <vector>

#include "bvhlab/homework/build.h"
#include "bvhlab/homework/split_key.h"
#include "bvhlab/util/parallel.h"

namespace bvhlab {

namespace {

/* Each split method puts the k smallest slots (by ByLowerCorner<axis>) first. */
struct Quickselect {
  template <class Less>
  static void split(std::span<Node> a, std::size_t k, std::size_t cutoff, Less less) {
    quickselect(a, k, cutoff, less);
  }
};
struct NthElement {
  template <class Less>
  static void split(std::span<Node> a, std::size_t k, std::size_t, Less less) {
    std::nth_element(a.begin(), a.begin() + k, a.end(), less);
  }
};
/* For slots already in leaf order: only the boxes are left to write. */
struct NoSplit {
  template <class Less>
  static void split(std::span<Node>, std::size_t, std::size_t, Less) {}
};
struct FullSort {
  template <class Less>
  static void split(std::span<Node> a, std::size_t, std::size_t, Less less) {
    std::sort(a.begin(), a.end(), less);
  }
};

template <class Split>
void split_on(int axis, std::span<Node> a, std::size_t k, std::size_t cutoff) {
  switch (axis) {
    case 0:
      Split::split(a, k, cutoff, ByLowerCorner<0>{});
      break;
    case 1:
      Split::split(a, k, cutoff, ByLowerCorner<1>{});
      break;
    default:
      Split::split(a, k, cutoff, ByLowerCorner<2>{});
      break;
  }
}

Aabb bounds_of(std::span<const Node> a) {
  Aabb box = Aabb::empty();
  for (const Node& n : a) box = merge(box, n.box);
  return box;
}

/* Splits slots[first, first + n) and recurses, then, on the way back up, writes the interior
   node's box over the slot of the last leaf on its left, which nothing reads again. */
template <class Split, bool Longest>
Aabb build_subtree(std::span<Node> slots, uint32_t first, uint32_t n, int depth,
                   std::size_t cutoff) {
  if (n == 1) return slots[first].box;
  const uint32_t left = left_size(n);
  const std::span<Node> range = slots.subspan(first, n);
  const int axis = Longest ? bounds_of(range).longest_axis() : depth % 3;
  split_on<Split>(axis, range, left, cutoff);
  const Aabb box =
      merge(build_subtree<Split, Longest>(slots, first, left, depth + 1, cutoff),
            build_subtree<Split, Longest>(slots, first + left, n - left, depth + 1, cutoff));
  Node& node = slots[first + left - 1];
  node.box = box;
  node.leaf |= uint32_t(axis) << Node::kPrimBits;
  return box;
}

/* Subtrees smaller than this are built whole by one thread. */
constexpr uint32_t kParallelMin = 1u << 15;

struct Subtree {
  uint32_t first, n;
  int depth;
};

/* Writes the boxes of the nodes of kParallelMin leaves or more, once every smaller subtree under
   them is built (their roots' boxes are in place). */
Aabb write_top_boxes(std::span<Node> slots, uint32_t first, uint32_t n, int depth, bool longest) {
  if (n == 1) return slots[first].box;
  if (n < kParallelMin) return slots[root_of(first, n)].box;
  const uint32_t left = left_size(n);
  const Aabb box = merge(write_top_boxes(slots, first, left, depth + 1, longest),
                         write_top_boxes(slots, first + left, n - left, depth + 1, longest));
  Node& node = slots[first + left - 1];
  node.box = box;  // the union of the node's leaves: the bounds its split axis was chosen from
  node.leaf |= uint32_t(longest ? box.longest_axis() : depth % 3) << Node::kPrimBits;
  return box;
}

/* The homework tree is lopsided where N is not a power of two (at 10^7 the root's left holds
   84% of the leaves), so splitting the threads in two at the root would leave one idle. Instead
   the large nodes are split level by level, each level's nodes shared among the threads, and
   the small subtrees left below them are then built whole, largest first, by whichever thread
   is free. The same splits as build_subtree's, so the same tree. */
template <class Split, bool Longest>
void build_parallel(std::span<Node> slots, std::size_t cutoff, int threads) {
  std::vector<Subtree> level{{0, uint32_t(slots.size()), 0}}, small;
  std::mutex found;
  while (!level.empty()) {
    std::vector<Subtree> next;
    parallel_for_each(level.size(), threads, [&](std::size_t i) {
      const auto [first, n, depth] = level[i];
      const uint32_t left = left_size(n);
      const std::span<Node> range = slots.subspan(first, n);
      split_on<Split>(Longest ? bounds_of(range).longest_axis() : depth % 3, range, left, cutoff);
      const std::lock_guard lock(found);
      for (const Subtree child :
           {Subtree{first, left, depth + 1}, Subtree{first + left, n - left, depth + 1}})
        (child.n < kParallelMin ? small : next).push_back(child);
    });
    level = std::move(next);
  }
  std::sort(small.begin(), small.end(), [](Subtree a, Subtree b) { return a.n > b.n; });
  parallel_for_each(small.size(), threads, [&](std::size_t i) {
    build_subtree<Split, Longest>(slots, small[i].first, small[i].n, small[i].depth, cutoff);
  });
  write_top_boxes(slots, 0, uint32_t(slots.size()), 0, Longest);
}

template <class Split, bool Longest>
void build_complete(std::span<Node> slots, const BuildConfig& config) {
  if (slots.empty()) return;
  if (config.threads > 1 && slots.size() >= kParallelMin) {
    build_parallel<Split, Longest>(slots, config.cutoff, config.threads);
  } else {
    build_subtree<Split, Longest>(slots, 0, uint32_t(slots.size()), 0, config.cutoff);
  }
}

}  // namespace

void build_homework(std::span<Node> slots, const BuildConfig& config) {
  build_complete<Quickselect, false>(slots, config);
}
void build_nth_element(std::span<Node> slots, const BuildConfig& config) {
  build_complete<NthElement, false>(slots, config);
}
void build_sort(std::span<Node> slots, const BuildConfig& config) {
  build_complete<FullSort, false>(slots, config);
}
void build_longest_axis(std::span<Node> slots, const BuildConfig& config) {
  build_complete<Quickselect, true>(slots, config);
}
void write_interior_nodes(std::span<Node> slots) {
  build_complete<NoSplit, false>(slots, {});
}

}  // namespace bvhlab
