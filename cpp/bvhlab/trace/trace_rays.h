#pragma once
// An image from any per-ray function: trace_frame's loop (one primary ray a pixel, row by row
// from the top, rows handed to `threads` threads in turn) for traversals outside traverse.h's
// registry.

#include <cstddef>

#include "bvhlab/geom/camera.h"
#include "bvhlab/trace/trace.h"
#include "bvhlab/util/parallel.h"

namespace bvhlab {

template <class TraceRay>
Frame trace_frame_with(const Camera& camera, TraceRay&& trace_ray, int threads = 1) {
  Frame frame{camera.width, camera.height,
              std::vector<Hit>(std::size_t(camera.width) * camera.height)};
  parallel_for_each(std::size_t(camera.height), threads, [&](std::size_t y) {
    Hit* row = frame.hits.data() + y * camera.width;
    for (int x = 0; x < camera.width; ++x) row[x] = trace_ray(camera.primary_ray(x, int(y)));
  });
  return frame;
}

/* The same through a counting per-ray function, trace_counted(ray, stats), with each pixel's
   cost gathered into `cost`. */
template <class TraceCounted>
Frame trace_frame_counted_with(const Camera& camera, FrameCost& cost, TraceCounted&& trace_counted,
                               int threads = 1) {
  const std::size_t pixels = std::size_t(camera.width) * camera.height;
  std::vector<TraversalStats> per_pixel(pixels);
  Frame frame{camera.width, camera.height, std::vector<Hit>(pixels)};
  parallel_for_each(std::size_t(camera.height), threads, [&](std::size_t y) {
    for (int x = 0; x < camera.width; ++x) {
      const std::size_t i = y * camera.width + x;
      frame.hits[i] = trace_counted(camera.primary_ray(x, int(y)), per_pixel[i]);
    }
  });
  cost = FrameCost::of(per_pixel);
  return frame;
}

}  // namespace bvhlab
