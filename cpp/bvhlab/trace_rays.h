#pragma once
// An image from any per-ray function: trace_frame's loop (one primary ray a pixel, row by row
// from the top, one thread) for traversals outside traverse.h's registry.

#include <cstddef>

#include "camera.h"
#include "trace.h"

namespace bvhlab {

template <class TraceRay>
Frame trace_frame_with(const Camera& camera, TraceRay&& trace_ray) {
  Frame frame{camera.width, camera.height,
              std::vector<Hit>(std::size_t(camera.width) * camera.height)};
  for (int y = 0; y < camera.height; ++y) {
    Hit* row = frame.hits.data() + std::size_t(y) * camera.width;
    for (int x = 0; x < camera.width; ++x) row[x] = trace_ray(camera.primary_ray(x, y));
  }
  return frame;
}

}  // namespace bvhlab
