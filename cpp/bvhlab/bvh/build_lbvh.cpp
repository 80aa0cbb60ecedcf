// LBVH (Karras 2012, "Maximizing Parallelism in the Construction of BVHs, Octrees, and k-d
// Trees"): 30-bit Morton codes of the centroids in their bounding box, sorted (an LSD radix sort,
// stable, so equal codes keep index order), and the binary radix tree over the sorted codes:
// each node's range splits where its highest differing bit changes (Karras's findSplit). Here the
// same tree is built top-down on one thread rather than with one thread per internal node; a run
// of equal codes splits at its middle (Karras appends the index to the key, to the same effect
// of a balanced split). Leaves are collapsed: every subtree of at most max_leaf_size primitives
// is one leaf, as with the SAH builders. Boxes are then filled in bottom-up.

#include <algorithm>
#include <array>
#include <bit>

#include "bvhlab/bvh/bvh_top_down.h"

namespace bvhlab {

namespace {

/* The 10 low bits of v spread to every third bit. */
uint32_t spread_bits(uint32_t v) {
  v = (v * 0x00010001u) & 0xFF0000FFu;
  v = (v * 0x00000101u) & 0x0F00F00Fu;
  v = (v * 0x00000011u) & 0xC30C30C3u;
  v = (v * 0x00000005u) & 0x49249249u;
  return v;
}

uint32_t quantize(float c, float lo, float scale) {
  return std::min(1023u, uint32_t(std::max(0.0f, (c - lo) * scale)));
}

/* Sorts the primitives by code: three stable passes of 10 bits. */
void radix_sort(std::vector<uint32_t>& codes, std::vector<uint32_t>& ids) {
  std::vector<uint32_t> codes2(codes.size()), ids2(ids.size());
  for (int shift = 0; shift < 30; shift += 10) {
    std::array<uint32_t, 1025> start{};
    for (const uint32_t c : codes) ++start[((c >> shift) & 1023) + 1];
    for (int k = 0; k < 1024; ++k) start[k + 1] += start[k];
    for (std::size_t i = 0; i < codes.size(); ++i) {
      const uint32_t at = start[(codes[i] >> shift) & 1023]++;
      codes2[at] = codes[i];
      ids2[at] = ids[i];
    }
    codes.swap(codes2);
    ids.swap(ids2);
  }
}

/* Where [begin, end)'s highest differing bit turns to 1; the middle if all codes are equal. */
uint32_t find_split(std::span<const uint32_t> codes, uint32_t begin, uint32_t end) {
  const uint32_t diff = codes[begin] ^ codes[end - 1];
  if (diff == 0) return begin + (end - begin) / 2;
  const uint32_t bit = 1u << (31 - std::countl_zero(diff));
  const auto it = std::partition_point(codes.begin() + begin, codes.begin() + end,
                                       [bit](uint32_t c) { return (c & bit) == 0; });
  return uint32_t(it - codes.begin());
}

}  // namespace

Bvh build_lbvh(std::span<const Aabb> boxes, const BvhConfig& config) {
  const uint32_t n = uint32_t(boxes.size());
  Bvh bvh;
  if (n == 0) return bvh;
  Aabb cbox = Aabb::empty();
  for (const Aabb& b : boxes) cbox = merge(cbox, {centroid(b), centroid(b)});
  float scale[3];
  for (int a = 0; a < 3; ++a) {
    const float extent = cbox.hi[a] - cbox.lo[a];
    scale[a] = extent > 0 ? 1024.0f / extent : 0.0f;
  }
  std::vector<uint32_t> codes(n), ids(n);
  for (uint32_t i = 0; i < n; ++i) {
    const Vec3 c = centroid(boxes[i]);
    codes[i] = spread_bits(quantize(c.x, cbox.lo.x, scale[0])) << 2 |
               spread_bits(quantize(c.y, cbox.lo.y, scale[1])) << 1 |
               spread_bits(quantize(c.z, cbox.lo.z, scale[2]));
    ids[i] = i;
  }
  radix_sort(codes, ids);

  bvh.nodes.reserve(2 * std::size_t{n} - 1);
  bvh.nodes.push_back({});
  struct Task {
    uint32_t node, begin, end;
  };
  std::vector<Task> tasks{{0, 0, n}};
  while (!tasks.empty()) {
    const Task t = tasks.back();
    tasks.pop_back();
    const uint32_t count = t.end - t.begin;
    bvh.nodes[t.node] = {Aabb::empty(), t.begin, count};
    if (count <= std::max(config.max_leaf_size, 1u)) continue;
    const uint32_t mid = find_split(codes, t.begin, t.end);
    const uint32_t child = uint32_t(bvh.nodes.size());
    bvh.nodes[t.node].first = child;
    bvh.nodes[t.node].count = 0;
    bvh.nodes.resize(bvh.nodes.size() + 2);
    tasks.push_back({child + 1, mid, t.end});
    tasks.push_back({child, t.begin, mid});
  }
  // Children come after their parents, so one backward pass fills every box.
  for (std::size_t i = bvh.nodes.size(); i-- > 0;) {
    BvhNode& node = bvh.nodes[i];
    node.box = node.is_leaf() ? range_box(boxes, std::span(ids).subspan(node.first, node.count))
                              : merge(bvh.nodes[node.first].box, bvh.nodes[node.first + 1].box);
  }
  bvh.prim_ids = std::move(ids);
  return bvh;
}

}  // namespace bvhlab
