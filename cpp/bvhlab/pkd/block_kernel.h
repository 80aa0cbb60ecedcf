#pragma once
// The P-k-d tree's bottom levels a SIMD step at a time: a subtree of at most four levels (1 + 2 +
// 4 + 8 = 15 nodes, most of the tree's nodes) is tested whole, one AVX-512 lane a node, instead
// of node by node. The planes below its root are not met: they only ever rule out spheres that
// the ray does not hit before its nearest hit, so testing them all finds the same nearest hit
// (hit.h's rule, an exact tie to the lower index) with the scalar test's own arithmetic
// (bvh/wide/leaf_kernels.h). In heap order each level of a subtree is one run of nodes.

#include <immintrin.h>

#include <cstdint>

#include "bvhlab/bvh/wide/leaf_kernels.h"
#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/pkd/pkd_tree.h"
#include "bvhlab/trace/batch_fn.h"
#include "bvhlab/util/cpu_features.h"

namespace bvhlab {

struct PkdBlockAvx512 {
  static constexpr int kLevels = 4;

  /* Nodes [node, node + nodes) of the floats `f`, nodes <= 4, packed into one register; a run
     past the tree's end is not addressed at all, not even masked. */
  BVHLAB_AVX512 static __m512 run(const float* f, uint64_t node, unsigned nodes) {
    return nodes == 0 ? _mm512_setzero_ps()
                      : _mm512_maskz_loadu_ps(__mmask16((1u << (4 * nodes)) - 1), f + 4 * node);
  }

  /* The subtree of node i, of at most kLevels levels, against the ray: the nearest hit into
     `best`, and whether an any-hit query is answered. Lanes 0-7 hold its fourth level, 8-11 its
     third, 12-13 its second, 14 node i. */
  template <Query query, class Stats>
  BVHLAB_AVX512 static bool test(const PkdView& tree, uint64_t i, const Ray& ray, Hit& best,
                                 Stats& stats) {
    static_assert(sizeof(PkdNode) == 4 * sizeof(float), "a node is x, y, z and its word");
    const uint64_t n = tree.nodes.size();
    const uint64_t first[4] = {8 * i + 7, 4 * i + 3, 2 * i + 1, i};
    constexpr uint64_t kWidth[4] = {8, 4, 2, 1};
    constexpr unsigned kLane[4] = {0, 8, 12, 14};
    unsigned count[4];
    __mmask16 lanes = 0;
    for (int k = 0; k < 4; ++k) {
      count[k] = unsigned(first[k] >= n ? 0 : n - first[k] < kWidth[k] ? n - first[k] : kWidth[k]);
      lanes |= __mmask16(((1u << count[k]) - 1) << kLane[k]);
    }
    const float* f = &tree.nodes.data()->center.x;
    __m512 v[4] = {run(f, first[0], count[0] < 4 ? count[0] : 4),
                   run(f, first[0] + 4, count[0] > 4 ? count[0] - 4 : 0),
                   run(f, first[1], count[1]), run(f, first[2], count[2])};
    v[3] = _mm512_mask_expandloadu_ps(v[3], 0x0F00, f + 4 * i);
    __m512 cx, cy, cz, words;
    SphereLanes16::rows(v, cx, cy, cz, words);
    __m512 radius = _mm512_set1_ps(tree.radius);
    if (!tree.radii.empty()) {
      radius = _mm512_setzero_ps();
      for (int k = 0; k < 4; ++k)
        if (count[k] != 0)
          radius = _mm512_mask_expandloadu_ps(radius, __mmask16(((1u << count[k]) - 1) << kLane[k]),
                                              &tree.radii[first[k]]);
    }
    // Every lane is a sphere test; a loop, as NoStats's counters only take ++.
    for (unsigned m = lanes; m != 0; m &= m - 1) ++stats.sphere_tests;
    __m512 t;
    const __mmask16 hit = SphereLanes16::hits(cx, cy, cz, radius, lanes, ray, best.t, t);
    if (hit == 0) return false;
    alignas(64) float ts[16];
    _mm512_store_ps(ts, t);
    for (unsigned m = hit; m != 0; m &= m - 1) {
      const unsigned lane = unsigned(__builtin_ctz(m));
      const int k = lane < 8 ? 0 : lane < 12 ? 1 : lane < 14 ? 2 : 3;
      const uint64_t node = first[k] + (lane - kLane[k]);
      const Hit h{ts[lane], tree.nodes[node].id(), uint32_t(node)};
      if (h.improves_on(best)) best = h;
      if constexpr (query == Query::any) return true;
    }
    return false;
  }
};

}  // namespace bvhlab
