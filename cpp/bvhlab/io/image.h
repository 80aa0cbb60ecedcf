#pragma once
// Images through OpenImageIO: the shaded render of a frame and heatmaps of per-pixel cost. Each
// is encoded into a FileSink (a temporary that OutputFiles renames into place once everything
// is written); the format follows the extension of the path it is for.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "bvhlab/geom/camera.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/homework/node.h"
#include "bvhlab/io/file_sink.h"
#include "bvhlab/trace/leaf_spheres.h"
#include "bvhlab/trace/trace.h"

namespace bvhlab {

/* The extensions an image can be written with, as help text: ".png, .jpg, ...". */
std::string image_extensions();

/* Empty if `path`'s extension is one of image_extensions() and this OpenImageIO can write it;
   else a message saying so. */
std::string image_extension_problem(const std::filesystem::path& path);

/* Each sphere a colour of its own (from its scene index), lit from the eye; misses dark grey.
   Throws std::runtime_error with the encoder's message when it fails. */
void write_render(FileSink& sink, const std::filesystem::path& format_of, const Frame& frame,
                  const LeafSpheres& leaf_spheres, const Camera& camera);

/* Per-pixel counts through OIIO's perceptually uniform "inferno" colour map, 0 black and
   `scale_max` bright yellow; when 0, the image's 99.5th percentile, so that a few outlying
   pixels do not darken the rest. */
void write_heatmap(FileSink& sink, const std::filesystem::path& format_of,
                   std::span<const uint32_t> counts, int width, int height, uint32_t scale_max = 0);

/* Ambient occlusion: each pixel's share of unoccluded rays, from black (every ray occluded) to
   white (none), in a linear grey; NaN, a pixel whose primary ray missed, the render's background
   colour. */
void write_occlusion(FileSink& sink, const std::filesystem::path& format_of,
                     std::span<const float> unoccluded, int width, int height);

/* The homework's "images of the hierarchy": the render, dimmed, with the wireframe boxes of the
   tree's nodes at the given depths (0 is the root) drawn over it, one colour per depth in
   the order given (yellow, cyan, pink, green). */
void write_hierarchy(FileSink& sink, const std::filesystem::path& format_of, const Frame& frame,
                     const LeafSpheres& leaf_spheres, const Camera& camera,
                     std::span<const Node> nodes, std::span<const int> depths);

}  // namespace bvhlab
