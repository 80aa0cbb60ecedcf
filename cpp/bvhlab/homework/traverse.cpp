#include "bvhlab/homework/traverse.h"

namespace bvhlab {

void gather_leaf_spheres(std::span<const Node> nodes, std::span<const Sphere> spheres,
                         std::span<Sphere> out) {
  for (std::size_t i = 0; i < nodes.size(); ++i) out[i] = spheres[nodes[i].prim()];
}

Buffer<Sphere> spheres_in_leaf_order(std::span<const Node> nodes, std::span<const Sphere> spheres) {
  Buffer<Sphere> ordered(nodes.size());
  gather_leaf_spheres(nodes, spheres, ordered);
  return ordered;
}

}  // namespace bvhlab
