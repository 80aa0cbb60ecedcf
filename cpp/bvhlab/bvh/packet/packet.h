#pragma once
// A packet of 16 rays in structure-of-arrays form, one SIMD lane a ray (Wald et al. 2001,
// "Interactive Rendering with Coherent Ray Tracing"); for primary rays, the pixels of a 4x4 tile
// (trace/primary.h).
// Neighbouring primary rays visit mostly the same nodes, so one node test serves the whole tile.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"

namespace bvhlab {

inline constexpr int kPacketSide = 4;
inline constexpr int kPacketSize = kPacketSide * kPacketSide;
using LaneMask = uint32_t; /* bit l: lane l */

/* Sixteen rays as they are (rays, origin, dir, tmin, tmax: the sphere test reads these) and as
   RayInv makes them for box tests (inv, inv_dir, negative). */
struct RayPacket {
  alignas(64) float origin[3][kPacketSize];
  alignas(64) float dir[3][kPacketSize];
  alignas(64) float inv_dir[3][kPacketSize];
  alignas(64) float tmin[kPacketSize];
  alignas(64) float tmax[kPacketSize];
  LaneMask negative[3] = {}; /* RayInv::sign per axis, one bit a lane */
  LaneMask valid = 0;        /* lanes that hold a ray to trace */
  Ray rays[kPacketSize];
  RayInv inv[kPacketSize];

  /* Lanes [0, lanes.size()) from `lanes` (1 to kPacketSize rays), valid where `valid_lanes`
     says; the lanes past them copy the first ray and are not valid. */
  RayPacket(std::span<const Ray> lanes, LaneMask valid_lanes) : valid(valid_lanes) {
    for (int l = 0; l < kPacketSize; ++l) {
      rays[l] = lanes[std::size_t(l) < lanes.size() ? std::size_t(l) : 0];
      inv[l] = RayInv(rays[l]);
      for (int a = 0; a < 3; ++a) {
        origin[a][l] = rays[l].origin[a];
        dir[a][l] = rays[l].dir[a];
        inv_dir[a][l] = inv[l].inv_dir[a];
        negative[a] |= LaneMask(inv[l].sign[a]) << l;
      }
      tmin[l] = rays[l].tmin;
      tmax[l] = rays[l].tmax;
    }
    valid &= LaneMask((uint64_t{1} << std::min<std::size_t>(lanes.size(), kPacketSize)) - 1);
  }
};

/* The nearest hit of each lane, as Hit holds one. */
struct PacketHits {
  alignas(64) float t[kPacketSize];
  alignas(64) uint32_t prim[kPacketSize];
  alignas(64) uint32_t leaf[kPacketSize];

  explicit PacketHits(const RayPacket& p) {
    for (int l = 0; l < kPacketSize; ++l) t[l] = p.tmax[l], prim[l] = leaf[l] = kNoHit;
  }
  Hit operator[](int l) const { return {t[l], prim[l], leaf[l]}; }
};

/* Work per lane, for the counted instantiation: what each ray took part in. */
struct PacketStats {
  TraversalStats lane[kPacketSize];

  void add(LaneMask mask, uint64_t TraversalStats::*field) {
    for (; mask != 0; mask &= mask - 1) ++(lane[__builtin_ctz(mask)].*field);
  }
};

}  // namespace bvhlab
