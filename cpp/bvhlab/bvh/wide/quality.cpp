#include "bvhlab/bvh/wide/quality.h"

namespace bvhlab {

namespace {

Aabb union_of_children(const WideNode& node) {
  Aabb box = Aabb::empty();
  for (int lane = 0; lane < kWidth; ++lane)
    if (node.used(lane)) box = merge(box, node.box(lane));
  return box;
}

}  // namespace

double embree_scale_sah(const WideBvh& wide) {
  if (wide.nodes.empty()) return 0;
  const double root = union_of_children(wide.nodes[0]).half_area();
  if (!(root > 0)) return 0;
  double sum = root;  // the root node, entered by every ray that hits the scene
  for (const WideNode& node : wide.nodes)
    for (int lane = 0; lane < kWidth; ++lane) {
      if (!node.used(lane)) continue;
      const double a = node.box(lane).half_area();
      const uint32_t blocks = (node.count[lane] + kEmbreeBlock - 1) / kEmbreeBlock;
      sum += node.count[lane] == 0 ? a : a * double(blocks);
    }
  return sum / root;
}

}  // namespace bvhlab
