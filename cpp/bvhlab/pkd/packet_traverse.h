#pragma once
// The P-k-d tree's packet traversal (Wald et al. 2015 trace packets too): 16 consecutive rays
// of a batch (for primary rays, a 4x4 tile) go down the tree together, each lane with its own
// interval, clipped at each node's planes exactly as the single-ray traversal (traverse.h)
// clips it. A node is visited for the lanes whose interval there is open and starts before their
// nearest hit so far; the child nearer to the first such lane is taken first, the other pushed
// with its lanes, which are checked again when it is popped. Whichever order a lane sees the
// children in, it tests every sphere that the single-ray traversal could not rule out, so its
// nearest hit is that traversal's bit for bit, as long as each node's interval holds every hit
// of its subtree (traverse.h's slack; a grazing hit could in principle fall outside it, and the
// two could then differ). An any-hit query drops a lane once it has a hit.

#include <span>

#include "bvhlab/trace/batch_fn.h"

namespace bvhlab {

/* pkd_packet16_avx512 (its sphere tests all lanes at once) and the portable pkd_packet16_scalar
   (one lane at a time) over a PkdView; the planes are met one lane at a time in both. */
void trace_pkd_packet16_avx512(const TreeView&, std::span<const Ray>, Query, std::span<Hit>, int);
void count_pkd_packet16_avx512(const TreeView&, std::span<const Ray>, Query, std::span<Hit>,
                               std::span<TraversalStats>, int);
void trace_pkd_packet16_scalar(const TreeView&, std::span<const Ray>, Query, std::span<Hit>, int);
void count_pkd_packet16_scalar(const TreeView&, std::span<const Ray>, Query, std::span<Hit>,
                               std::span<TraversalStats>, int);

}  // namespace bvhlab
