#include "bvhlab/bvh/wide/traverse.h"

#include <type_traits>

#include "bvhlab/bvh/traverse.h"
#include "bvhlab/bvh/wide/kernels.h"
#include "bvhlab/bvh/wide/leaf_kernels.h"
#include "bvhlab/homework/traverse.h"
#include "bvhlab/trace/batch.h"

namespace bvhlab {

namespace {

/* Pending children: at most kWidth - 1 left over per level of a tree of depth <= kBvhMaxDepth
   (a wide node is at least one binary level below its parent), plus one node's kWidth. */
inline constexpr int kWideStack = (kWidth - 1) * kBvhMaxDepth + kWidth;

/* Insertion sort of the k <= 8 hit children by entry; equal entries keep lane order. */
inline void sort_by_entry(int k, float* dist, uint32_t* lanes) {
  for (int i = 1; i < k; ++i) {
    const float d = dist[i];
    const uint32_t l = lanes[i];
    int j = i;
    for (; j > 0 && dist[j - 1] > d; --j) dist[j] = dist[j - 1], lanes[j] = lanes[j - 1];
    dist[j] = d;
    lanes[j] = l;
  }
}

/* A leaf's spheres: a lane a sphere with AVX-512 (leaf_kernels.h), one after another else. */
template <class Kernel, Query query, class Stats>
inline bool test_leaf(const WideView& w, uint32_t first, uint32_t count, const Ray& ray, Hit& best,
                      Stats& stats) {
  if constexpr (std::is_same_v<Kernel, WideAvx512>)
    return SphereLanes16::leaf<query>(w.prim_ids, w.leaf_spheres, first, count, ray, best, stats);
  else
    return test_bvh_leaf<query>(w.prim_ids, w.leaf_spheres, first, count, ray, best, stats);
}

/* The loop, shared by every node test; each entry point below flattens it into its own
   instruction set, so the kernel inlines. */
template <class Kernel, Query query, class Stats>
inline Hit trace_wide(const WideView& w, const Ray& ray, Stats& stats) {
  if (w.nodes.empty()) return {};
  Hit best{ray.tmax, kNoHit};
  const WideRay wr{RayInv(ray)};
  struct Pending {
    uint32_t ref, count;
    float entry;
  };
  Pending stack[kWideStack];
  int size = 0;
  uint32_t at = 0;
  for (;;) {
    const WideNode& node = w.nodes[at];
    ++stats.nodes_visited;
    if constexpr (!std::is_same_v<Stats, NoStats>)
      for (int lane = 0; lane < kWidth; ++lane) stats.box_tests += node.used(lane) ? 1 : 0;
    float dist[kWidth];
    uint32_t lanes[kWidth];
    const int k = Kernel::test(node, wr, ray.tmin, best.t, dist, lanes);
    sort_by_entry(k, dist, lanes);
    for (int i = k - 1; i > 0; --i)
      stack[size++] = {node.ref[lanes[i]], node.count[lanes[i]], dist[i]};
    if (k > 0) {  // the nearest is visited now, not pushed; entered already within best.t
      if (node.count[lanes[0]] == 0) {
        at = node.ref[lanes[0]];
        continue;
      }
      ++stats.nodes_visited;
      if (test_leaf<Kernel, query>(w, node.ref[lanes[0]], node.count[lanes[0]], ray, best, stats))
        return best;
    }
    for (;;) {
      if (size == 0) return best;
      const Pending p = stack[--size];
      if (p.entry > best.t) continue;
      if (p.count == 0) {
        at = p.ref;
        break;
      }
      ++stats.nodes_visited;
      if (test_leaf<Kernel, query>(w, p.ref, p.count, ray, best, stats)) return best;
    }
  }
}

/* A chunk of rays; `stats` is null on the timed path. Each entry point below flattens this into
   its own instruction set, so the kernel and the traversal inline into the loops. */
template <class Kernel, Query query>
inline void wide_rays_for(const WideView& w, std::span<const Ray> rays, Hit* hits,
                          TraversalStats* stats) {
  if (stats == nullptr) {
    NoStats none{};
    for (std::size_t i = 0; i < rays.size(); ++i)
      hits[i] = trace_wide<Kernel, query>(w, rays[i], none);
  } else {
    for (std::size_t i = 0; i < rays.size(); ++i)
      hits[i] = trace_wide<Kernel, query>(w, rays[i], stats[i]);
  }
}
template <class Kernel>
inline void wide_rays(const WideView& w, std::span<const Ray> rays, Query query, Hit* hits,
                      TraversalStats* stats) {
  if (query == Query::closest) return wide_rays_for<Kernel, Query::closest>(w, rays, hits, stats);
  wide_rays_for<Kernel, Query::any>(w, rays, hits, stats);
}

using WideRaysFn = void (*)(const WideView&, std::span<const Ray>, Query, Hit*, TraversalStats*);

void scalar_rays(const WideView& w, std::span<const Ray> r, Query q, Hit* h, TraversalStats* s) {
  wide_rays<WideScalar>(w, r, q, h, s);
}
BVHLAB_AVX2 __attribute__((flatten)) void avx2_rays(const WideView& w, std::span<const Ray> r,
                                                    Query q, Hit* h, TraversalStats* s) {
  wide_rays<WideAvx2>(w, r, q, h, s);
}
BVHLAB_AVX512 __attribute__((flatten)) void avx512_rays(const WideView& w, std::span<const Ray> r,
                                                        Query q, Hit* h, TraversalStats* s) {
  wide_rays<WideAvx512>(w, r, q, h, s);
}

/* A batch in chunks, one call of the kernel's loop a chunk. */
template <WideRaysFn rays_fn>
void wide_batch(const TreeView& tree, std::span<const Ray> rays, Query query, std::span<Hit> hits,
                TraversalStats* stats, int threads) {
  const WideView& w = std::get<WideView>(tree);
  for_each_chunk(rays.size(), threads, [&](std::size_t first, std::size_t n) {
    rays_fn(w, rays.subspan(first, n), query, hits.data() + first,
            stats != nullptr ? stats + first : nullptr);
  });
}

}  // namespace

void trace_wide8_avx512(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                        int threads) {
  wide_batch<avx512_rays>(t, r, q, h, nullptr, threads);
}
void count_wide8_avx512(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                        std::span<TraversalStats> s, int threads) {
  wide_batch<avx512_rays>(t, r, q, h, s.data(), threads);
}
void trace_wide8_avx2(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                      int threads) {
  wide_batch<avx2_rays>(t, r, q, h, nullptr, threads);
}
void count_wide8_avx2(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                      std::span<TraversalStats> s, int threads) {
  wide_batch<avx2_rays>(t, r, q, h, s.data(), threads);
}
void trace_wide8_scalar(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                        int threads) {
  wide_batch<scalar_rays>(t, r, q, h, nullptr, threads);
}
void count_wide8_scalar(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                        std::span<TraversalStats> s, int threads) {
  wide_batch<scalar_rays>(t, r, q, h, s.data(), threads);
}

}  // namespace bvhlab
