#pragma once
// Traversal of the 8-wide BVH (wide_bvh.h): at each node all eight child boxes are tested at once
// (bvh/wide/kernels.h), the hit children are ordered by entry distance and pushed farthest first,
// so the nearest is visited next; popped entries beyond the nearest hit so far are dropped. An
// any-hit query returns at the first sphere hit. Three node tests, each its own batch functions
// (batch_fn.h), registered in trace/traversals.cpp: AVX-512VL, AVX2, and a portable scalar loop.

#include <span>

#include "bvhlab/bvh/wide/wide_bvh.h"
#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/trace/batch_fn.h"

namespace bvhlab {

struct WideView {
  std::span<const WideNode> nodes;
  std::span<const uint32_t> prim_ids;
  std::span<const Sphere> leaf_spheres; /* prim_ids order, as BvhView's */
};

/* wide8_avx512, wide8_avx2 and wide8_scalar over a WideView. */
void trace_wide8_avx512(const TreeView&, std::span<const Ray>, Query, std::span<Hit>, int);
void count_wide8_avx512(const TreeView&, std::span<const Ray>, Query, std::span<Hit>,
                        std::span<TraversalStats>, int);
void trace_wide8_avx2(const TreeView&, std::span<const Ray>, Query, std::span<Hit>, int);
void count_wide8_avx2(const TreeView&, std::span<const Ray>, Query, std::span<Hit>,
                      std::span<TraversalStats>, int);
void trace_wide8_scalar(const TreeView&, std::span<const Ray>, Query, std::span<Hit>, int);
void count_wide8_scalar(const TreeView&, std::span<const Ray>, Query, std::span<Hit>,
                        std::span<TraversalStats>, int);

}  // namespace bvhlab
