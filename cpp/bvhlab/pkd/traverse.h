#pragma once
// Tracing one ray through the P-k-d tree, front to back (Wald et al. 2015): every node visited
// tests its own sphere, then clips the ray's interval at its split plane widened, for each
// child, by the largest radius in that child's subtree (the one radius of a uniform scene, a
// bound kept for the top subtrees otherwise), since a sphere whose centre is on one side can
// reach that far across. The child on the ray's side of the plane is visited first with the part
// of the interval before the far plane; the other is kept, with the part after the near plane,
// for when the nearest hit so far still lies beyond its start. No boxes: the intervals, inside
// the scene's box, are the only bounds.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "bvhlab/geom/aabb.h"
#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/pkd/pkd_tree.h"
#include "bvhlab/trace/batch_fn.h"

namespace bvhlab {

/* Float slack that keeps the intervals conservative: a plane is widened by this share of its
   coordinate and the reach, and an interval end by this share of its t and the reach, far more
   than the rounding of a plane or of its t. A grazing ray's computed hit can in principle err by
   more (about sqrt(eps) r); no ray of the tests, grazing ones included, finds it culled. */
inline constexpr float kPkdSlack = 0x1p-18f;

/* Narrows [t0, t1] to the ray's part inside `box` (Williams et al. 2005), widened by the slack:
   the root's cell, which the planes below do not bound. A NaN, from an origin on a plane of a
   slab the ray runs along, leaves the interval as it was. */
inline void clip_to_bounds(const Aabb& box, const RayInv& r, float& t0, float& t1) {
  float lo = t0, hi = t1;
  for (int a = 0; a < 3; ++a) {
    const float pad = kPkdSlack * (std::fabs(box.lo[a]) + std::fabs(box.hi[a]));
    const float low = box.lo[a] - pad, high = box.hi[a] + pad;
    const float enters = ((r.sign[a] != 0 ? high : low) - r.origin[a]) * r.inv_dir[a];
    const float leaves = ((r.sign[a] != 0 ? low : high) - r.origin[a]) * r.inv_dir[a];
    lo = enters > lo ? enters : lo;
    hi = leaves < hi ? leaves : hi;
  }
  // Scaled rather than offset, so that an infinite end, a miss, stays one.
  t0 = std::max(t0, lo * (lo >= 0.0f ? 1.0f - kPkdSlack : 1.0f + kPkdSlack));
  t1 = std::min(t1, hi * (hi >= 0.0f ? 1.0f + kPkdSlack : 1.0f - kPkdSlack));
}

/* A node's split plane s as its children's spheres bound it: the left subtree's reach at most
   `upper` above it, the right's at most `lower` below, widened by the slack. */
struct PkdPlanes {
  float upper, lower;
};
inline PkdPlanes widened_planes(float s, float left_reach, float right_reach) {
  return {s + left_reach + kPkdSlack * (std::fabs(s) + left_reach),
          s - right_reach - kPkdSlack * (std::fabs(s) + right_reach)};
}

/* Along a ray not parallel to the plane, rising (the ray's sign 0 on the axis, the left child
   near) or falling: the t at which it leaves the near child's side and at which it enters the
   far one's, widened by the slack on the scale of `reach`. */
struct PkdCrossing {
  float near_end, far_start;
};
inline PkdCrossing cross_planes(PkdPlanes planes, float o, float inv_dir, bool rising,
                                float reach) {
  const float leaves_near = ((rising ? planes.upper : planes.lower) - o) * inv_dir;
  const float enters_far = ((rising ? planes.lower : planes.upper) - o) * inv_dir;
  return {leaves_near + kPkdSlack * (std::fabs(leaves_near) + reach),
          enters_far - kPkdSlack * (std::fabs(enters_far) + reach)};
}

/* No bottom blocks: every node is visited on its own. */
struct PkdNodeByNode {
  static constexpr int kLevels = 0;
};

/* Bottom: how a subtree of the last Bottom::kLevels levels is met (block_kernel.h), node by node
   by default. Flattened: a call to the sphere test would spill the ray's interval and the nearest
   hit, which every visit reads, from the registers a call may clobber. */
template <Query query, class Bottom = PkdNodeByNode, class Stats>
[[gnu::flatten]] Hit trace_pkd(const PkdView& tree, const Ray& ray, Stats& stats) {
  const uint64_t n = tree.nodes.size();
  Hit best{ray.tmax, kNoHit};
  if (n == 0) return {};  // a miss, as every traversal's empty tree
  const RayInv inv(ray);
  struct Pending {
    uint64_t node;
    float t0, t1, reach;
    int cycle;
  };
  Pending stack[64];  // one entry a level at most: the tree is at most 31 levels deep
  int top = 0;
  uint64_t node = 0;
  int cycle = 0;  // the node's depth mod 3, carried down: its axis where the axes cycle
  float t0 = ray.tmin, t1 = ray.tmax, reach = tree.reach_of(0, tree.radius);
  clip_to_bounds(tree.bounds, inv, t0, t1);
  for (;;) {
    while (node < n && t0 <= t1 && t0 <= best.t) {
      ++stats.nodes_visited;
      if constexpr (Bottom::kLevels > 0) {
        if (((node + 1) << Bottom::kLevels) > n) {  // no level below the block's last
          if (Bottom::template test<query>(tree, node, ray, best, stats)) return best;
          break;
        }
      }
      ++stats.sphere_tests;
      const PkdNode& p = tree.nodes[node];
      const uint64_t left = 2 * node + 1, right = left + 1;
      // The children's line is on its way while the sphere is tested.
      if (left < n) __builtin_prefetch(tree.nodes.data() + left);
      const Hit hit{intersect({p.center, tree.radius_of(node)}, ray, best.t), p.id(),
                    uint32_t(node)};
      if (hit.t != std::numeric_limits<float>::infinity() && hit.improves_on(best)) {
        best = hit;
        if constexpr (query == Query::any) return best;
      }
      if (left >= n) break;  // a leaf: no plane to clip at
      const int axis = tree.split == PkdSplit::cycling ? cycle : p.stored_axis();
      cycle = cycle == 2 ? 0 : cycle + 1;
      const float left_reach = tree.reach_of(left, reach),
                  right_reach = tree.reach_of(right, reach);
      const PkdPlanes planes = widened_planes(p.center[axis], left_reach, right_reach);
      const float o = inv.origin[axis];
      if (inv.dir[axis] == 0.0f) {  // parallel to the plane: a side holds the ray or it does not
        const bool in_left = o <= planes.upper, in_right = o >= planes.lower;
        if (in_left && in_right && right < n) stack[top++] = {right, t0, t1, right_reach, cycle};
        node = in_left ? left : in_right ? right : n;
        reach = in_left ? left_reach : right_reach;
        continue;
      }
      // Where the ray leaves the near child's side and enters the far one's, in its own order.
      const bool rising = inv.sign[axis] == 0;
      const PkdCrossing c = cross_planes(planes, o, inv.inv_dir[axis], rising, reach);
      const uint64_t far = rising ? right : left;
      if (far < n && !(c.far_start > t1))  // NaN, 0 * inf on a plane, keeps the far child
        stack[top++] = {far, std::max(t0, c.far_start), t1, rising ? right_reach : left_reach,
                        cycle};
      node = rising ? left : right;
      reach = rising ? left_reach : right_reach;
      t1 = std::min(t1, c.near_end);
    }
    if (top == 0) return best;
    const Pending& next = stack[--top];
    node = next.node, t0 = next.t0, t1 = next.t1, reach = next.reach, cycle = next.cycle;
  }
}

}  // namespace bvhlab
