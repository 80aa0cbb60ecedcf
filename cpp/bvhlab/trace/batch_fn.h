#pragma once
// The shape of the one interface every traversal of every tree kind has (batch.h): a batch of
// rays, a query kind, a hit a ray out, a thread count. Declared apart from batch.h so that each
// tree kind's header can declare its batch functions without the other kinds' views.

#include <cstdint>
#include <span>

#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"

namespace bvhlab {

/* closest: the nearest hit in [tmin, tmax] (hit.h's rule for ties). any: whether any sphere is
   hit in [tmin, tmax] (occlusion); the hit returned is one such, not necessarily the nearest. */
enum class Query : uint8_t { closest, any };
inline constexpr Query kQueries[] = {Query::closest, Query::any};
inline constexpr const char* kQueryNames[] = {"closest", "any"};

/* An any-hit answer that knows the ray is occluded but not by which sphere (Embree's
   rtcOccluded): Hit.prim is then this, never kNoHit. */
inline constexpr uint32_t kOccluded = kNoHit - 1;

/* The tree kinds; TreeView (batch.h) holds one of each's view, in this order. */
enum class TreeKind : uint8_t { homework, bvh, wide_bvh, embree, pkd };
inline constexpr const char* kTreeKindNames[] = {"homework", "bvh", "wide_bvh", "embree", "pkd"};

struct TreeView;

/* hits[i] answers rays[i] (hits.size() == rays.size()), the batch shared among `threads`
   threads; the answers do not depend on the thread count. */
using TraceBatchFn = void (*)(const TreeView& tree, std::span<const Ray> rays, Query query,
                              std::span<Hit> hits, int threads);
/* The same through the counting instantiation, with each ray's work in stats[i]. */
using CountBatchFn = void (*)(const TreeView& tree, std::span<const Ray> rays, Query query,
                              std::span<Hit> hits, std::span<TraversalStats> stats, int threads);

}  // namespace bvhlab
