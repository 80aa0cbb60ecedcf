#include "trace.h"

#include "parallel.h"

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
  const std::size_t pixels = std::size_t(camera.width) * camera.height;
  Frame frame{camera.width, camera.height, std::vector<Hit>(pixels)};
  std::vector<TraversalStats> per_pixel(pixels);
  parallel_for_each(std::size_t(camera.height), threads, [&](std::size_t y) {
    for (int x = 0; x < camera.width; ++x) {
      const std::size_t i = y * camera.width + x;
      frame.hits[i] = traversal.trace_counted(scene, camera.primary_ray(x, int(y)), per_pixel[i]);
    }
  });
  cost.box_tests.resize(pixels);
  cost.total = {};
  for (std::size_t i = 0; i < pixels; ++i) {
    cost.box_tests[i] = uint32_t(per_pixel[i].box_tests);
    cost.total += per_pixel[i];
  }
  return frame;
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
