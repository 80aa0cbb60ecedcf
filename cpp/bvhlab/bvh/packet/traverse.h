#pragma once
// Packet traversal of the explicit binary BVH (bvh.h): 16 consecutive rays of a batch go down the
// tree together as one packet (packet.h); for primary rays, a 4x4 tile (trace/primary.h). At an
// interior node both children's boxes are tested for the lanes that entered the node; the child
// nearer to the first lane that enters both is taken, the other pushed with its lanes, which are
// tested again when it is popped, against their nearest hits by then. Leaves test their spheres
// for the lanes that reached them. Every lane's hit is the one the single-ray traversal finds:
// each lane sees the same tests with the same arithmetic, and a node is left out for a lane only
// when that lane's own box test fails. Lanes whose ray has tmin > tmax take no part. An any-hit
// query drops a lane once a leaf gives it a hit, and ends when every lane has one.

#include <span>

#include "bvhlab/bvh/packet/packet.h"
#include "bvhlab/trace/batch_fn.h"

namespace bvhlab {

/* packet16_avx512 and the portable packet16_scalar over a BvhView. */
void trace_packet16_avx512(const TreeView&, std::span<const Ray>, Query, std::span<Hit>, int);
void count_packet16_avx512(const TreeView&, std::span<const Ray>, Query, std::span<Hit>,
                           std::span<TraversalStats>, int);
void trace_packet16_scalar(const TreeView&, std::span<const Ray>, Query, std::span<Hit>, int);
void count_packet16_scalar(const TreeView&, std::span<const Ray>, Query, std::span<Hit>,
                           std::span<TraversalStats>, int);

}  // namespace bvhlab
