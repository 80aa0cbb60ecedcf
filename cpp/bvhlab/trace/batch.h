#pragma once
// The one interface every traversal of every tree kind has: a batch of rays in, a hit a ray out
// (batch_fn.h), and the registry line that names it (Traversal; the table is traversals.h's).
// A batch is split in chunks of whole 16-ray packets, so the packet traversals see 16
// consecutive rays as one packet; the traversal is chosen once a batch, never once a ray.

#include <algorithm>
#include <cstddef>
#include <span>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "bvhlab/bvh/packet/packet.h"
#include "bvhlab/bvh/traverse.h"
#include "bvhlab/bvh/wide/traverse.h"
#include "bvhlab/homework/traverse.h"
#include "bvhlab/pkd/pkd_tree.h"
#include "bvhlab/trace/batch_fn.h"
#include "bvhlab/util/parallel.h"

namespace bvhlab {

struct Camera;
namespace embree {
class EmbreeSpheres;
}

/* A tree of any kind as its traversals read it: the views by value (they are spans), Embree's
   scene by pointer. The alternative's index is its TreeKind. */
struct TreeView
    : std::variant<SceneView, BvhView, WideView, const embree::EmbreeSpheres*, PkdView> {
  using variant::variant;
  TreeKind kind() const { return TreeKind(index()); }
};

/* One line of the registry: a traversal of one tree kind, with one box test. */
struct Traversal {
  std::string_view name;
  TreeKind tree;
  /* Rays it traces together, as one packet: 16 (a 4x4 tile of the image) for the packet
     traversals, 1 for those that trace a ray at a time. */
  int rays_per_packet;
  /* The box test: one of slab_names() where takes_slab (the homework tree's traversals, one line
     each), else the one the code has ("williams" for bvhlab's kernels, "embree" for Embree,
     "planes" for the P-k-d tree, which has none). */
  std::string_view slab;
  bool takes_slab;
  /* Another name for the fastest supported line that has it ("packet16", "wide8"), or "". */
  std::string_view alias;
  uint8_t queries; /* bit q: answers Query q (kClosestAndAny for every line today) */
  /* Whether Query::any stops at the first hit; where not, any-hit is answered by the closest-hit
     traversal, which is correct but does all its work. */
  bool any_exits_early;
  bool (*supported)(); /* whether this CPU can run it */
  TraceBatchFn trace;
  CountBatchFn trace_counted; /* nullptr where it counts nothing (Embree) */
  /* Every pixel's nearest hit (trace.h's trace_frame), for a line that traces the image its own
     way: Embree's, which hints its ray queries coherent and checks for errors once an image, not
     once a piece. nullptr elsewhere: the image is handed to `trace` a piece at a time. */
  std::vector<Hit> (*trace_image)(const TreeView& tree, const Camera& camera,
                                  int threads) = nullptr;

  bool supports(Query q) const { return (queries >> int(q) & 1) != 0; }
  bool counts() const { return trace_counted != nullptr; }
  bool traces_packets() const { return rays_per_packet > 1; }
};

inline constexpr uint8_t kClosestAndAny = 0b11;

/* Rays a thread takes at a time: whole packets, few enough to stay in cache. */
inline constexpr std::size_t kBatchChunk = 64 * 16;

/* fn(first, count) over [0, n) in chunks of kBatchChunk, handed to `threads` threads in turn. */
template <class Fn>
void for_each_chunk(std::size_t n, int threads, Fn&& fn) {
  const std::size_t chunks = (n + kBatchChunk - 1) / kBatchChunk;
  if (threads <= 1 || chunks <= 1) return fn(std::size_t{0}, n);
  parallel_for_each(chunks, threads, [&](std::size_t c) {
    const std::size_t first = c * kBatchChunk;
    fn(first, std::min(kBatchChunk, n - first));
  });
}

/* The batch functions of a single-ray traversal of View, `One::trace<Query, Stats>(view, ray,
   stats)`: each query and each of timed and counted is its own instantiation. */
template <class View, class One>
struct EachRay {
  static void trace(const TreeView& tree, std::span<const Ray> rays, Query query,
                    std::span<Hit> hits, int threads) {
    const View& view = std::get<View>(tree);
    for_each_chunk(rays.size(), threads, [&](std::size_t first, std::size_t n) {
      NoStats none{};
      if (query == Query::closest) {
        for (std::size_t i = first; i < first + n; ++i)
          hits[i] = One::template trace<Query::closest>(view, rays[i], none);
      } else {
        for (std::size_t i = first; i < first + n; ++i)
          hits[i] = One::template trace<Query::any>(view, rays[i], none);
      }
    });
  }
  static void counted(const TreeView& tree, std::span<const Ray> rays, Query query,
                      std::span<Hit> hits, std::span<TraversalStats> stats, int threads) {
    const View& view = std::get<View>(tree);
    for_each_chunk(rays.size(), threads, [&](std::size_t first, std::size_t n) {
      for (std::size_t i = first; i < first + n; ++i)
        hits[i] = query == Query::closest
                      ? One::template trace<Query::closest>(view, rays[i], stats[i])
                      : One::template trace<Query::any>(view, rays[i], stats[i]);
    });
  }
};

/* Lanes that hold a ray to trace: those of `lanes` whose interval is not empty. */
inline LaneMask lanes_to_trace(std::span<const Ray> lanes) {
  LaneMask valid = 0;
  for (std::size_t l = 0; l < lanes.size(); ++l)
    valid |= lanes[l].tmin <= lanes[l].tmax ? LaneMask{1} << l : 0;
  return valid;
}

/* The batch functions of a 16-ray packet traversal of View, `Packets::trace<Query, Stats>(view,
   packet, hits, stats)` (Stats NoStats when timed, PacketStats when counted): 16 consecutive
   rays a packet, the last maybe short, chunks of whole packets shared among threads. Each query
   and each Stats is its own instantiation, so the timed one copies no counts. */
template <class View, class Packets>
struct EachPacket {
  static void trace(const TreeView& tree, std::span<const Ray> rays, Query query,
                    std::span<Hit> hits, int threads) {
    if (query == Query::closest)
      return batch<Query::closest, NoStats>(tree, rays, hits, {}, threads);
    batch<Query::any, NoStats>(tree, rays, hits, {}, threads);
  }
  static void counted(const TreeView& tree, std::span<const Ray> rays, Query query,
                      std::span<Hit> hits, std::span<TraversalStats> stats, int threads) {
    if (query == Query::closest)
      return batch<Query::closest, PacketStats>(tree, rays, hits, stats, threads);
    batch<Query::any, PacketStats>(tree, rays, hits, stats, threads);
  }

 private:
  template <Query query, class Stats>
  static void batch(const TreeView& tree, std::span<const Ray> rays, std::span<Hit> hits,
                    std::span<TraversalStats> stats, int threads) {
    const View& view = std::get<View>(tree);
    for_each_chunk(rays.size(), threads, [&](std::size_t first, std::size_t n) {
      for (std::size_t i = first; i < first + n; i += kPacketSize) {
        const std::span<const Ray> lanes =
            rays.subspan(i, std::min<std::size_t>(kPacketSize, first + n - i));
        const RayPacket p(lanes, lanes_to_trace(lanes));
        PacketHits best(p);
        Stats lane_stats{};
        Packets::template trace<query, Stats>(view, p, best, lane_stats);
        for (std::size_t l = 0; l < lanes.size(); ++l) {
          hits[i + l] = best[int(l)];
          if constexpr (!std::is_same_v<Stats, NoStats>) stats[i + l] = lane_stats.lane[l];
        }
      }
    });
  }
};

/* One ray as a batch of one: for tests and tools, never a hot loop. */
inline Hit trace_one(const Traversal& t, const TreeView& tree, const Ray& ray,
                     Query query = Query::closest) {
  Hit hit;
  t.trace(tree, std::span(&ray, 1), query, std::span(&hit, 1), 1);
  return hit;
}

}  // namespace bvhlab
