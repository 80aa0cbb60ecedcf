#include "bvhlab/bvh/packet/traverse.h"

#include <array>
#include <type_traits>

#include "bvhlab/bvh/packet/kernels.h"
#include "bvhlab/util/parallel.h"
#include "bvhlab/util/registry.h"

namespace bvhlab {

namespace {

/* Per lane, PacketStats gathers what the single-ray traversal's counters do; NoStats nothing. */
template <class Stats>
inline void count(Stats& stats, LaneMask mask, uint64_t TraversalStats::*field, int times = 1) {
  if constexpr (!std::is_same_v<Stats, NoStats>)
    for (int i = 0; i < times; ++i) stats.add(mask, field);
}

template <class Kernel, class Stats>
inline void trace_packet(const BvhView& bvh, const RayPacket& p, PacketHits& best, Stats& stats) {
  if (bvh.nodes.empty()) return;
  alignas(64) float entry[2][kPacketSize];
  count(stats, p.valid, &TraversalStats::box_tests);
  LaneMask active = Kernel::box(bvh.nodes[0].box, p, best, p.valid, entry[0]);
  struct Pending {
    uint32_t node;
    LaneMask lanes;
  };
  Pending stack[kBvhMaxDepth];  // one pending sibling per level at most
  int size = 0;
  uint32_t at = 0;
  while (active != 0) {
    const BvhNode& node = bvh.nodes[at];
    count(stats, active, &TraversalStats::nodes_visited);
    if (node.is_leaf()) {
      count(stats, active, &TraversalStats::sphere_tests, int(node.count));
      Kernel::leaf(bvh.prim_ids, bvh.leaf_spheres, node.first, node.count, p, active, best);
    } else {
      count(stats, active, &TraversalStats::box_tests, 2);
      const LaneMask left = Kernel::box(bvh.nodes[node.first].box, p, best, active, entry[0]);
      const LaneMask right = Kernel::box(bvh.nodes[node.first + 1].box, p, best, active, entry[1]);
      if (left != 0 && right != 0) {
        const LaneMask both = left & right;
        const int l = __builtin_ctz(both != 0 ? both : left);
        const bool right_first = both != 0 && entry[1][l] < entry[0][l];
        stack[size++] = {node.first + (right_first ? 0 : 1), right_first ? left : right};
        at = node.first + (right_first ? 1 : 0);
        active = right_first ? right : left;
        continue;
      }
      if ((left | right) != 0) {
        at = node.first + (left != 0 ? 0 : 1);
        active = left | right;
        continue;
      }
    }
    active = 0;
    while (active == 0 && size > 0) {  // lanes that have found nearer hits since drop out
      const Pending pending = stack[--size];
      count(stats, pending.lanes, &TraversalStats::box_tests);
      at = pending.node;
      active = Kernel::box(bvh.nodes[at].box, p, best, pending.lanes, entry[0]);
    }
  }
}

void scalar_fast(const BvhView& b, const RayPacket& p, PacketHits& h) {
  NoStats none{};
  trace_packet<PacketScalar>(b, p, h, none);
}
void scalar_counted(const BvhView& b, const RayPacket& p, PacketHits& h, PacketStats& s) {
  trace_packet<PacketScalar>(b, p, h, s);
}
BVHLAB_AVX512 __attribute__((flatten)) void avx512_fast(const BvhView& b, const RayPacket& p,
                                                        PacketHits& h) {
  NoStats none{};
  trace_packet<PacketAvx512>(b, p, h, none);
}
BVHLAB_AVX512 __attribute__((flatten)) void avx512_counted(const BvhView& b, const RayPacket& p,
                                                           PacketHits& h, PacketStats& s) {
  trace_packet<PacketAvx512>(b, p, h, s);
}

constexpr std::array kPacketTraversals{
    PacketTraversal{"packet16_avx512", cpu_has_avx512, avx512_fast, avx512_counted},
    PacketTraversal{"packet16_scalar", cpu_has_any, scalar_fast, scalar_counted},
};

/* Calls fn(packet, x0, y0) for every 4x4 tile, rows of tiles shared among `threads`. */
template <class Fn>
void for_each_tile(const Camera& camera, int threads, Fn&& fn) {
  const int across = (camera.width + kPacketSide - 1) / kPacketSide;
  const int down = (camera.height + kPacketSide - 1) / kPacketSide;
  parallel_for_each(std::size_t(down), threads, [&](std::size_t row) {
    for (int tx = 0; tx < across; ++tx) {
      const int x0 = tx * kPacketSide, y0 = int(row) * kPacketSide;
      fn(RayPacket::tile(camera, x0, y0), x0, y0);
    }
  });
}

/* fn(l, i) for each valid lane l of the tile at (x0, y0), i its pixel's index. */
template <class Fn>
void for_each_lane(const Camera& camera, const RayPacket& p, int x0, int y0, Fn&& fn) {
  for (LaneMask m = p.valid; m != 0; m &= m - 1) {
    const int l = __builtin_ctz(m);
    fn(l, std::size_t(y0 + l / kPacketSide) * camera.width + std::size_t(x0 + l % kPacketSide));
  }
}

}  // namespace

std::span<const PacketTraversal> packet_traversals() {
  return kPacketTraversals;
}

const PacketTraversal* find_packet_traversal(std::string_view name) {
  return find_named(packet_traversals(), name);
}

const PacketTraversal& fastest_packet_traversal() {
  return first_supported(packet_traversals());
}

Frame trace_frame_packets(const BvhView& bvh, const Camera& camera, const PacketTraversal& t,
                          int threads) {
  Frame frame{camera.width, camera.height,
              std::vector<Hit>(std::size_t(camera.width) * camera.height)};
  for_each_tile(camera, threads, [&](const RayPacket& p, int x0, int y0) {
    PacketHits hits(p);
    t.trace(bvh, p, hits);
    for_each_lane(camera, p, x0, y0, [&](int l, std::size_t i) { frame.hits[i] = hits[l]; });
  });
  return frame;
}

Frame trace_frame_packets_counted(const BvhView& bvh, const Camera& camera,
                                  const PacketTraversal& t, FrameCost& cost, int threads) {
  const std::size_t pixels = std::size_t(camera.width) * camera.height;
  Frame frame{camera.width, camera.height, std::vector<Hit>(pixels)};
  std::vector<TraversalStats> per_pixel(pixels);
  for_each_tile(camera, threads, [&](const RayPacket& p, int x0, int y0) {
    PacketHits hits(p);
    PacketStats stats;
    t.trace_counted(bvh, p, hits, stats);
    for_each_lane(camera, p, x0, y0, [&](int l, std::size_t i) {
      frame.hits[i] = hits[l];
      per_pixel[i] = stats.lane[l];
    });
  });
  cost = FrameCost::of(per_pixel);
  return frame;
}

}  // namespace bvhlab
