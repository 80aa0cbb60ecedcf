#include "trace.h"

#include "parallel.h"
#include "trace_rays.h"

#include <algorithm>

namespace bvhlab {

Frame trace_frame(const SceneView& scene, const Camera& camera, const Traversal& traversal,
                  int threads) {
  Frame frame{camera.width, camera.height,
              std::vector<Hit>(std::size_t(camera.width) * camera.height)};
  parallel_for_each(std::size_t(camera.height), threads, [&](std::size_t y) {
    Hit* row = frame.hits.data() + y * camera.width;
    for (int x = 0; x < camera.width; ++x) row[x] = traversal.trace(scene, camera.primary_ray(x, int(y)));
  });
  return frame;
}

Frame trace_frame_counted(const SceneView& scene, const Camera& camera,
                          const Traversal& traversal, FrameCost& cost, int threads) {
  return trace_frame_counted_with(
      camera, cost,
      [&](const Ray& ray, TraversalStats& stats) { return traversal.trace_counted(scene, ray, stats); },
      threads);
}

uint64_t checksum(std::span<const Hit> hits) {
  uint64_t sum = 0;
  for (const Hit& h : hits) sum += h.prim == kNoHit ? 0 : uint64_t{h.prim} + 1;
  return sum;
}

uint64_t hit_pixels(std::span<const Hit> hits) {
  return uint64_t(std::count_if(hits.begin(), hits.end(), [](const Hit& h) { return h.prim != kNoHit; }));
}

}  // namespace bvhlab
