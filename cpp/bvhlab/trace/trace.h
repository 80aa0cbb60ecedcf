#pragma once
// Tracing an image: the camera's primary rays as one batch (primary.h) through a registered
// traversal (batch.h, found in traversals.h), the nearest hit kept, no shading rays.

#include <cstdint>
#include <span>
#include <vector>

#include "bvhlab/geom/camera.h"
#include "bvhlab/geom/hit.h"
#include "bvhlab/trace/batch.h"
#include "bvhlab/trace/traversals.h"

namespace bvhlab {

/* The hits of every pixel, row by row from the top. */
struct Frame {
  int width = 0;
  int height = 0;
  std::vector<Hit> hits;
};

/* Per-pixel work, from the counted traversal (for heatmaps and per-ray averages). */
struct FrameCost {
  std::vector<uint32_t> box_tests; /* per pixel */
  TraversalStats total;

  /* From each pixel's counters. */
  static FrameCost of(std::span<const TraversalStats> per_pixel) {
    FrameCost cost{std::vector<uint32_t>(per_pixel.size()), {}};
    for (std::size_t i = 0; i < per_pixel.size(); ++i) {
      cost.box_tests[i] = uint32_t(per_pixel[i].box_tests);
      cost.total += per_pixel[i];
    }
    return cost;
  }
};

/* Traces every pixel of `tree` (of the traversal's kind) with `threads` threads; the same frame
   whatever the thread count. */
Frame trace_frame(const TreeView& tree, const Camera& camera, const Traversal& traversal,
                  int threads = 1);
Frame trace_frame(const SceneView& tree, const Camera& camera, const Traversal& traversal,
                  int threads = 1);
/* The same frame through the counting instantiation, with its cost per pixel; the traversal
   must count (Traversal::counts). */
Frame trace_frame_counted(const TreeView& tree, const Camera& camera, const Traversal& traversal,
                          FrameCost& cost, int threads = 1);
Frame trace_frame_counted(const SceneView& tree, const Camera& camera, const Traversal& traversal,
                          FrameCost& cost, int threads = 1);

/* The image's fingerprint: sum over pixels of (primitive + 1), 0 for a miss. */
uint64_t checksum(std::span<const Hit> hits);
uint64_t hit_pixels(std::span<const Hit> hits);

}  // namespace bvhlab
