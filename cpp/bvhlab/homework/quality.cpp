#include "bvhlab/homework/quality.h"

#include <algorithm>

namespace bvhlab {

namespace {

double aspect(const Aabb& box) {
  const Vec3 e = box.extent();
  const double longest = std::max({e.x, e.y, e.z}), shortest = std::min({e.x, e.y, e.z});
  return shortest > 0 ? longest / shortest : longest > 0 ? 1e9 : 1.0;
}

struct Totals {
  double interior_area = 0, leaf_area = 0, weighted_aspect = 0;
  uint64_t interior = 0, thin = 0;
};

void accumulate(std::span<const Node> nodes, std::span<const Sphere> leaves, uint32_t first,
                uint32_t n, Totals& t) {
  if (n == 1) {
    t.leaf_area += bounds(leaves[first]).half_area();
    return;
  }
  const Aabb& box = nodes[root_of(first, n)].box;
  const double a = aspect(box);
  t.interior_area += box.half_area();
  t.weighted_aspect += box.half_area() * a;
  t.interior += 1;
  t.thin += a > 4.0 ? 1 : 0;
  const uint32_t left = left_size(n);
  accumulate(nodes, leaves, first, left, t);
  accumulate(nodes, leaves, first + left, n - left, t);
}

}  // namespace

TreeQuality tree_quality(std::span<const Node> nodes, std::span<const Sphere> leaf_spheres) {
  const uint32_t n = uint32_t(nodes.size());
  TreeQuality q;
  if (n < 2) {
    q.sah_cost = kIntersectionCost * double(n);
    return q;
  }
  Totals t;
  accumulate(nodes, leaf_spheres, 0, n, t);
  const double root_area = nodes[root_of(0, n)].box.half_area();
  q.sah_cost = (kTraversalCost * t.interior_area + kIntersectionCost * t.leaf_area) / root_area;
  q.area_weighted_aspect = t.weighted_aspect / t.interior_area;
  q.thin_fraction = double(t.thin) / double(t.interior);
  double spine_area = 0, spine_weighted = 0;
  for (uint32_t first = 0, size = n; size >= 2;) {
    const Aabb& box = nodes[root_of(first, size)].box;
    spine_area += box.half_area();
    spine_weighted += box.half_area() * aspect(box);
    ++q.right_spine_length;
    const uint32_t left = left_size(size);
    first += left;
    size -= left;
  }
  q.right_spine_aspect = spine_weighted / spine_area;
  return q;
}

}  // namespace bvhlab
