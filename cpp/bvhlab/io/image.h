#pragma once
// Images through OpenImageIO: the shaded render of a frame and heatmaps of per-pixel cost. Each
// file is written atomically; the format follows the file's extension (.png, .exr, .tif, ...).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "bvhlab/geom/camera.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/homework/node.h"
#include "bvhlab/trace/trace.h"

namespace bvhlab {

/* Each sphere a colour of its own (from its scene index), lit from the eye; misses dark grey.
   Returns an error message, empty on success. */
std::string write_render(const std::filesystem::path& path, const Frame& frame,
                         std::span<const Sphere> leaf_spheres, const Camera& camera);

/* Per-pixel counts through OIIO's perceptually uniform "inferno" colour map, 0 black and
   `scale_max` bright yellow; when 0, the image's 99.5th percentile, so that a few outlying
   pixels do not darken the rest. */
std::string write_heatmap(const std::filesystem::path& path, std::span<const uint32_t> counts,
                          int width, int height, uint32_t scale_max = 0);

/* The homework's "images of the hierarchy": the render, dimmed, with the wireframe boxes of the
   tree's nodes at the given depths (0 is the root) drawn over it, one colour per depth in
   the order given (yellow, cyan, pink, green). */
std::string write_hierarchy(const std::filesystem::path& path, const Frame& frame,
                            std::span<const Sphere> leaf_spheres, const Camera& camera,
                            std::span<const Node> nodes, std::span<const int> depths);

}  // namespace bvhlab
