#include "bvhlab/trace/trace.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "bvhlab/trace/primary.h"

namespace bvhlab {

Frame trace_frame(const TreeView& tree, const Camera& camera, const Traversal& traversal,
                  int threads) {
  if (traversal.trace_image != nullptr)
    return {camera.width, camera.height, traversal.trace_image(tree, camera, threads)};
  return {
      camera.width, camera.height,
      primary_hits(camera, threads,
                   [&](std::span<const Ray> rays, std::span<Hit> hits, std::span<TraversalStats>) {
                     traversal.trace(tree, rays, Query::closest, hits, 1);
                   })};
}

Frame trace_frame(const SceneView& tree, const Camera& camera, const Traversal& traversal,
                  int threads) {
  return trace_frame(TreeView(tree), camera, traversal, threads);
}

Frame trace_frame_counted(const TreeView& tree, const Camera& camera, const Traversal& traversal,
                          FrameCost& cost, int threads) {
  if (!traversal.counts())
    throw std::invalid_argument(std::string(traversal.name) + " counts no work");
  std::vector<TraversalStats> per_pixel;
  Frame frame{
      camera.width, camera.height,
      primary_hits(
          camera, threads,
          [&](std::span<const Ray> rays, std::span<Hit> hits, std::span<TraversalStats> stats) {
            traversal.trace_counted(tree, rays, Query::closest, hits, stats, 1);
          },
          &per_pixel)};
  cost = FrameCost::of(per_pixel);
  return frame;
}

Frame trace_frame_counted(const SceneView& tree, const Camera& camera, const Traversal& traversal,
                          FrameCost& cost, int threads) {
  return trace_frame_counted(TreeView(tree), camera, traversal, cost, threads);
}

uint64_t checksum(std::span<const Hit> hits) {
  uint64_t sum = 0;
  for (const Hit& h : hits) sum += h.prim == kNoHit ? 0 : uint64_t{h.prim} + 1;
  return sum;
}

uint64_t hit_pixels(std::span<const Hit> hits) {
  return uint64_t(
      std::count_if(hits.begin(), hits.end(), [](const Hit& h) { return h.prim != kNoHit; }));
}

}  // namespace bvhlab
