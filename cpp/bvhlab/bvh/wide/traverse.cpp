#include "bvhlab/bvh/wide/traverse.h"

#include <array>
#include <type_traits>

#include "bvhlab/bvh/traverse.h"
#include "bvhlab/bvh/wide/kernels.h"
#include "bvhlab/homework/traverse.h"
#include "bvhlab/util/registry.h"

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

/* The loop, shared by every node test; each entry point below flattens it into its own
   instruction set, so the kernel inlines. */
template <class Kernel, class Stats>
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
      test_bvh_leaf(w.prim_ids, w.leaf_spheres, node.ref[lanes[0]], node.count[lanes[0]], ray, best,
                    stats);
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
      test_bvh_leaf(w.prim_ids, w.leaf_spheres, p.ref, p.count, ray, best, stats);
    }
  }
}

Hit scalar_fast(const WideView& w, const Ray& r) {
  NoStats none{};
  return trace_wide<WideScalar>(w, r, none);
}
Hit scalar_counted(const WideView& w, const Ray& r, TraversalStats& s) {
  return trace_wide<WideScalar>(w, r, s);
}
BVHLAB_AVX2 __attribute__((flatten)) Hit avx2_fast(const WideView& w, const Ray& r) {
  NoStats none{};
  return trace_wide<WideAvx2>(w, r, none);
}
BVHLAB_AVX2 __attribute__((flatten)) Hit avx2_counted(const WideView& w, const Ray& r,
                                                      TraversalStats& s) {
  return trace_wide<WideAvx2>(w, r, s);
}
BVHLAB_AVX512 __attribute__((flatten)) Hit avx512_fast(const WideView& w, const Ray& r) {
  NoStats none{};
  return trace_wide<WideAvx512>(w, r, none);
}
BVHLAB_AVX512 __attribute__((flatten)) Hit avx512_counted(const WideView& w, const Ray& r,
                                                          TraversalStats& s) {
  return trace_wide<WideAvx512>(w, r, s);
}

constexpr std::array kWideTraversals{
    WideTraversal{"wide8_avx512", cpu_has_avx512, avx512_fast, avx512_counted},
    WideTraversal{"wide8_avx2", cpu_has_avx2, avx2_fast, avx2_counted},
    WideTraversal{"wide8_scalar", cpu_has_any, scalar_fast, scalar_counted},
};

}  // namespace

std::span<const WideTraversal> wide_traversals() {
  return kWideTraversals;
}

const WideTraversal* find_wide_traversal(std::string_view name) {
  return find_named(wide_traversals(), name);
}

const WideTraversal& fastest_wide_traversal() {
  return first_supported(wide_traversals());
}

}  // namespace bvhlab
