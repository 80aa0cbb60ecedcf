#pragma once
// Traversal of the 8-wide BVH (wide_bvh.h): at each node all eight child boxes are tested at once
// (bvh/wide/kernels.h), the hit children are ordered by entry distance and pushed farthest first,
// so the nearest is visited next; popped entries beyond the nearest hit so far are dropped. Three
// node tests, chosen at run time: AVX-512VL, AVX2, and a portable scalar loop for other CPUs.

#include <span>
#include <string_view>

#include "bvhlab/bvh/wide/wide_bvh.h"
#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/geom/sphere.h"

namespace bvhlab {

struct WideView {
  std::span<const WideNode> nodes;
  std::span<const uint32_t> prim_ids;
  std::span<const Sphere> leaf_spheres; /* prim_ids order, as BvhView's */
};

using WideTraceFn = Hit (*)(const WideView&, const Ray&);
using WideCountedFn = Hit (*)(const WideView&, const Ray&, TraversalStats&);

struct WideTraversal {
  std::string_view name; /* wide8_avx512, wide8_avx2, wide8_scalar */
  bool (*supported)();   /* whether this CPU can run it (__builtin_cpu_supports) */
  WideTraceFn trace;
  WideCountedFn trace_counted;
};

/* All three, fastest first, whether or not this CPU has them. */
std::span<const WideTraversal> wide_traversals();
/* The one with this name, or nullptr. */
const WideTraversal* find_wide_traversal(std::string_view name);
/* The first this CPU supports (the scalar one always is). */
const WideTraversal& fastest_wide_traversal();

}  // namespace bvhlab
