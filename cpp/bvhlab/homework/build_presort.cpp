// The homework's tree by sorting once per axis up front instead of partitioning at every node
// (as in Wald and Havran 2006 for kd-trees): each node takes the first half of its range in the
// list sorted on its axis, and the other two lists are split stably by membership, which keeps
// them sorted. The same sets as quickselect's, so the same tree.

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "bvhlab/homework/build.h"
#include "bvhlab/homework/split_key.h"

namespace bvhlab {

namespace {

struct Presorted {
  std::array<std::vector<uint32_t>, 3> by_axis; /* input positions, sorted by split_key */
  std::vector<uint8_t> on_left;
  std::vector<uint32_t> scratch;

  /* Leaves [first, first + n) at `depth`: splits every list's range the same way. */
  void split(uint32_t first, uint32_t n, int depth) {
    if (n == 1) return;
    const int axis = depth % 3;
    const uint32_t left = left_size(n);
    const auto range = [&](int a) { return by_axis[a].begin() + first; };
    for (auto it = range(axis); it != range(axis) + left; ++it) on_left[*it] = 1;
    for (int a = 0; a < 3; ++a) {
      if (a == axis) continue;
      auto begin = range(a), end = begin + n;
      auto to_left = scratch.begin(), to_right = scratch.begin() + left;
      for (auto it = begin; it != end; ++it) *(on_left[*it] ? to_left++ : to_right++) = *it;
      std::copy(scratch.begin(), scratch.begin() + n, begin);
    }
    for (auto it = range(axis); it != range(axis) + left; ++it) on_left[*it] = 0;
    split(first, left, depth + 1);
    split(first + left, n - left, depth + 1);
  }
};

}  // namespace

void build_presort(std::span<Node> slots, const BuildConfig&) {
  const std::size_t n = slots.size();
  if (n == 0) return;
  const std::vector<Node> input(slots.begin(), slots.end());
  Presorted p{{}, std::vector<uint8_t>(n), std::vector<uint32_t>(n)};
  std::vector<std::pair<uint64_t, uint32_t>> keyed(n);
  for (int a = 0; a < 3; ++a) {
    for (uint32_t i = 0; i < n; ++i) keyed[i] = {split_key(input[i], a), i};
    std::sort(keyed.begin(), keyed.end());
    p.by_axis[a].resize(n);
    for (std::size_t i = 0; i < n; ++i) p.by_axis[a][i] = keyed[i].second;
  }
  p.split(0, uint32_t(n), 0);
  for (std::size_t i = 0; i < n; ++i) slots[i] = input[p.by_axis[0][i]];
  write_interior_nodes(slots);
}

}  // namespace bvhlab
