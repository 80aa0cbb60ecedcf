#pragma once
// Packet traversal of the explicit binary BVH (bvh.h): a 4x4 tile of primary rays goes down the
// tree together (packet.h). At an interior node both children's boxes are tested for the lanes
// that entered the node; the child nearer to the first lane that enters both is taken, the other
// pushed with its lanes, which are tested again when it is popped, against their nearest hits by
// then. Leaves test their spheres for the lanes that reached them. Every lane's hit is the one
// the single-ray traversal finds: each lane sees the same tests with the same arithmetic, and a
// node is left out for a lane only when that lane's own box test fails.

#include <span>
#include <string_view>

#include "bvhlab/bvh/packet/packet.h"
#include "bvhlab/bvh/traverse.h"
#include "bvhlab/geom/camera.h"
#include "bvhlab/trace/trace.h"

namespace bvhlab {

using PacketTraceFn = void (*)(const BvhView&, const RayPacket&, PacketHits&);
using PacketCountedFn = void (*)(const BvhView&, const RayPacket&, PacketHits&, PacketStats&);

struct PacketTraversal {
  std::string_view name; /* packet16_avx512, packet16_scalar */
  bool (*supported)();   /* whether this CPU can run it */
  PacketTraceFn trace;
  PacketCountedFn trace_counted;
};

/* packet16_avx512, then the portable packet16_scalar. */
std::span<const PacketTraversal> packet_traversals();
/* The traversal with this name, or nullptr. */
const PacketTraversal* find_packet_traversal(std::string_view name);
/* The first this CPU supports. */
const PacketTraversal& fastest_packet_traversal();

/* Every pixel, a 4x4 tile a packet, rows of tiles handed to `threads` threads in turn; the same
   frame as trace_frame_with of the single-ray traversal, whatever the thread count. */
Frame trace_frame_packets(const BvhView& bvh, const Camera& camera, const PacketTraversal& t,
                          int threads = 1);
/* The same through the counting instantiation, with each ray's share of the work in `cost`. */
Frame trace_frame_packets_counted(const BvhView& bvh, const Camera& camera,
                                  const PacketTraversal& t, FrameCost& cost, int threads = 1);

}  // namespace bvhlab
