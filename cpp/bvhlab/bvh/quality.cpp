#include "bvhlab/bvh/quality.h"

#include <algorithm>
#include <cmath>

#include "bvhlab/bvh/homework_bvh.h"
#include "bvhlab/geom/rng.h"
#include "bvhlab/homework/quality.h"

namespace bvhlab {

namespace {

double node_cost(const BvhNode& n) {
  return n.is_leaf() ? kIntersectionCost * double(n.count) : kTraversalCost;
}

/* A unit vector uniform on the sphere, by rejection from the cube. */
Vec3 random_unit(SplitMix64& rng) {
  for (;;) {
    const Vec3 v{2 * rng.next_float() - 1, 2 * rng.next_float() - 1, 2 * rng.next_float() - 1};
    const float d2 = dot(v, v);
    if (d2 > 1e-4f && d2 <= 1.0f) return normalize(v);
  }
}

bool holds(const Aabb& b, Vec3 p) {
  return b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y && b.lo.z <= p.z &&
         p.z <= b.hi.z;
}

/* Each node's primitives are prim_ids[range_lo, range_hi): leaves' runs, merged upwards. */
struct Ranges {
  std::vector<uint32_t> lo, hi, position;  // position[prim]: where prim_ids holds it
};
Ranges ranges_of(const Bvh& bvh) {
  Ranges r{std::vector<uint32_t>(bvh.nodes.size()), std::vector<uint32_t>(bvh.nodes.size()),
           std::vector<uint32_t>(bvh.prim_ids.size())};
  for (std::size_t i = 0; i < bvh.prim_ids.size(); ++i) r.position[bvh.prim_ids[i]] = uint32_t(i);
  for (std::size_t i = bvh.nodes.size(); i-- > 0;) {
    const BvhNode& n = bvh.nodes[i];
    r.lo[i] = n.is_leaf() ? n.first : std::min(r.lo[n.first], r.lo[n.first + 1]);
    r.hi[i] = n.is_leaf() ? n.first + n.count : std::max(r.hi[n.first], r.hi[n.first + 1]);
  }
  return r;
}

void estimate_epo(const Bvh& bvh, std::span<const Sphere> spheres, uint32_t samples, uint64_t seed,
                  BvhQuality& q) {
  const Ranges ranges = ranges_of(bvh);
  std::vector<double> area_cdf(spheres.size());
  double total = 0;
  for (std::size_t i = 0; i < spheres.size(); ++i)
    area_cdf[i] = total += double(spheres[i].radius) * spheres[i].radius;
  SplitMix64 rng(seed);
  double sum = 0, sum2 = 0;
  std::vector<uint32_t> stack;
  for (uint32_t s = 0; s < samples; ++s) {
    const double u = (double(rng.next() >> 11) + 0.5) * 0x1p-53 * total;
    const uint32_t prim = uint32_t(std::min(
        spheres.size() - 1,
        std::size_t(std::lower_bound(area_cdf.begin(), area_cdf.end(), u) - area_cdf.begin())));
    const Vec3 p = spheres[prim].center + spheres[prim].radius * random_unit(rng);
    const uint32_t at = ranges.position[prim];
    double x = 0;
    stack.assign(1, 0);
    while (!stack.empty()) {
      const uint32_t i = stack.back();
      stack.pop_back();
      const BvhNode& n = bvh.nodes[i];
      if (!holds(n.box, p)) continue;
      if (at < ranges.lo[i] || at >= ranges.hi[i]) x += node_cost(n);
      if (!n.is_leaf()) stack.insert(stack.end(), {n.first, n.first + 1});
    }
    sum += x;
    sum2 += x * x;
  }
  q.epo_samples = samples;
  q.epo = sum / samples;
  q.epo_stderr = std::sqrt(std::max(0.0, sum2 / samples - q.epo * q.epo) / samples);
}

}  // namespace

BvhQuality bvh_quality(const Bvh& bvh, std::span<const Sphere> spheres, uint32_t epo_samples,
                       uint64_t seed) {
  BvhQuality q;
  if (bvh.nodes.empty()) return q;
  q.nodes = bvh.nodes.size();
  std::vector<int> depth(bvh.nodes.size(), 0);
  const double root_area = bvh.nodes[0].box.half_area();
  double cost = 0;
  for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
    const BvhNode& n = bvh.nodes[i];
    cost += node_cost(n) * n.box.half_area();
    if (n.is_leaf()) {
      ++q.leaves;
      q.depth = std::max(q.depth, depth[i]);
      if (q.leaf_sizes.size() <= n.count) q.leaf_sizes.resize(n.count + 1);
      ++q.leaf_sizes[n.count];
    } else {
      depth[n.first] = depth[n.first + 1] = depth[i] + 1;
    }
  }
  // A root of no area (one point-like primitive) costs its leaf's test, as in quality.h.
  q.sah_cost = root_area > 0 ? cost / root_area : node_cost(bvh.nodes[0]);
  q.bytes_per_sphere = double(bvh.bytes()) / double(bvh.prim_ids.size());
  if (epo_samples > 0) estimate_epo(bvh, spheres, epo_samples, seed, q);
  return q;
}

Bvh bvh_of_complete_tree(std::span<const Node> nodes, std::span<const Sphere> leaf_spheres) {
  std::vector<Aabb> boxes(nodes.size());  // in scene order, as a builder's input
  for (std::size_t i = 0; i < nodes.size(); ++i) boxes[nodes[i].prim()] = bounds(leaf_spheres[i]);
  return bvh_of_complete_tree(nodes, std::span<const Aabb>(boxes));
}

}  // namespace bvhlab
