// The homework's builder and its variants, which differ only in how a subarray is split.
//
// "Find the smallest k such that 2^k >= N; partition the objects so that the first 2^(k-1) are in
// the left portion of the array, according to their smaller x coordinate. Do the same for the two
// partitions, except use the smaller y coordinate, and repeat this process, cycling through the
// three coordinates, until the partition sizes reach 1." (The key: split_key.h.)

#include <algorithm>
#include <cstdint>

#include "build.h"
#include "parallel.h"
#include "split_key.h"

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
    case 0: Split::split(a, k, cutoff, ByLowerCorner<0>{}); break;
    case 1: Split::split(a, k, cutoff, ByLowerCorner<1>{}); break;
    default: Split::split(a, k, cutoff, ByLowerCorner<2>{}); break;
  }
}

Aabb bounds_of(std::span<const Node> a) {
  Aabb box = Aabb::empty();
  for (const Node& n : a) box = merge(box, n.box);
  return box;
}

/* Subtrees smaller than this are built on the thread that reached them. */
constexpr uint32_t kParallelMin = 1u << 15;

/* Splits slots[first, first + n) and recurses, then, on the way back up, writes the interior
   node's box over the slot of the last leaf on its left, which nothing reads again. The two
   subtrees touch disjoint slots, so with threads to spare they are built side by side. */
template <class Split, bool Longest>
Aabb build_subtree(std::span<Node> slots, uint32_t first, uint32_t n, int depth,
                   std::size_t cutoff, int threads) {
  if (n == 1) return slots[first].box;
  const uint32_t left = left_size(n);
  const std::span<Node> range = slots.subspan(first, n);
  const int axis = Longest ? bounds_of(range).longest_axis() : depth % 3;
  split_on<Split>(axis, range, left, cutoff);
  Aabb left_box, right_box;
  maybe_in_parallel(
      threads > 1 && n >= kParallelMin,
      [&] {
        left_box = build_subtree<Split, Longest>(slots, first, left, depth + 1, cutoff, threads / 2);
      },
      [&] {
        right_box = build_subtree<Split, Longest>(slots, first + left, n - left, depth + 1, cutoff,
                                                  threads - threads / 2);
      });
  const Aabb box = merge(left_box, right_box);
  Node& node = slots[first + left - 1];
  node.box = box;
  node.leaf |= uint32_t(axis) << Node::kPrimBits;
  return box;
}

template <class Split, bool Longest>
void build_complete(std::span<Node> slots, const BuildConfig& config) {
  if (slots.empty()) return;
  build_subtree<Split, Longest>(slots, 0, uint32_t(slots.size()), 0, config.cutoff,
                                config.threads);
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
void write_interior_nodes(std::span<Node> slots) { build_complete<NoSplit, false>(slots, {}); }

}  // namespace bvhlab
