#include "bvhlab/trace/trace.h"

#include "bvhlab/trace/trace_rays.h"

#include <algorithm>

namespace bvhlab {

Frame trace_frame(const SceneView& scene, const Camera& camera, const Traversal& traversal,
                  int threads) {
  return trace_frame_with(
      camera, [&](const Ray& ray) { return traversal.trace(scene, ray); }, threads);
}

Frame trace_frame_counted(const SceneView& scene, const Camera& camera, const Traversal& traversal,
                          FrameCost& cost, int threads) {
  return trace_frame_counted_with(
      camera, cost,
      [&](const Ray& ray, TraversalStats& stats) {
        return traversal.trace_counted(scene, ray, stats);
      },
      threads);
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
