#pragma once
// The primary image as one batch of rays in 4x4-tile order: rows of tiles from the top, tiles
// left to right, and in a tile lane l is pixel (x0 + l % 4, y0 + l / 4), so 16 consecutive rays
// are a coherent tile (what the packet traversals trace as one packet). A tile that runs past
// the image's right or bottom edge is padded with its first pixel's ray given an empty interval
// (tmin > tmax), which every traversal misses at once and which maps to no pixel. The batch is
// made and traced a piece of a row of tiles at a time, so the rays stay in cache, rows handed to
// threads in turn; making it is part of the trace, as making each ray was.

#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "bvhlab/geom/camera.h"
#include "bvhlab/geom/hit.h"
#include "bvhlab/util/parallel.h"

namespace bvhlab {

inline constexpr int kTileSide = 4;
inline constexpr int kTileRays = kTileSide * kTileSide;

/* The tiles across and down `camera`'s image. */
inline int tiles_across(const Camera& camera) {
  return (camera.width + kTileSide - 1) / kTileSide;
}
inline int tiles_down(const Camera& camera) {
  return (camera.height + kTileSide - 1) / kTileSide;
}

/* Ray k of the tile at (x0, y0), and its pixel's index (or -1 for padding). */
inline std::ptrdiff_t tile_ray(const Camera& camera, int x0, int y0, int lane, Ray& ray) {
  const int x = x0 + lane % kTileSide, y = y0 + lane / kTileSide;
  if (x < camera.width && y < camera.height) {
    ray = camera.primary_ray(x, y);
    return std::ptrdiff_t(y) * camera.width + x;
  }
  ray = camera.primary_ray(x0, y0);
  ray.tmin = 1.0f, ray.tmax = 0.0f;
  return -1;
}

/* The whole batch at once, with each ray's pixel (-1 for padding): for tests and for tracing
   rays other than through the frame below. */
inline std::vector<Ray> primary_rays(const Camera& camera, std::vector<std::ptrdiff_t>* pixels) {
  std::vector<Ray> rays(std::size_t(tiles_across(camera)) * tiles_down(camera) * kTileRays);
  if (pixels != nullptr) pixels->resize(rays.size());
  std::size_t k = 0;
  for (int y0 = 0; y0 < camera.height; y0 += kTileSide)
    for (int x0 = 0; x0 < camera.width; x0 += kTileSide)
      for (int lane = 0; lane < kTileRays; ++lane, ++k) {
        const std::ptrdiff_t pixel = tile_ray(camera, x0, y0, lane, rays[k]);
        if (pixels != nullptr) (*pixels)[k] = pixel;
      }
  return rays;
}

/* The image through `trace(rays, hits, stats)`, which answers a piece of the batch (stats is
   empty unless `per_pixel`, which then gets each pixel's work). */
template <class Trace>
std::vector<Hit> primary_hits(const Camera& camera, int threads, Trace&& trace,
                              std::vector<TraversalStats>* per_pixel = nullptr) {
  constexpr int kPieceTiles = 16;  // 256 rays: with their hits, 13 KiB, in L1
  const std::size_t pixels = std::size_t(camera.width) * camera.height;
  std::vector<Hit> image(pixels);
  if (per_pixel != nullptr) per_pixel->assign(pixels, {});
  const int across = tiles_across(camera);
  parallel_for_each(std::size_t(tiles_down(camera)), threads, [&](std::size_t row) {
    std::array<Ray, kPieceTiles * kTileRays> rays;
    std::array<Hit, kPieceTiles * kTileRays> hits;
    std::array<std::ptrdiff_t, kPieceTiles * kTileRays> pixel;
    for (int t0 = 0; t0 < across; t0 += kPieceTiles) {
      const std::size_t n = std::size_t(std::min(kPieceTiles, across - t0)) * kTileRays;
      for (std::size_t k = 0; k < n; ++k)
        pixel[k] = tile_ray(camera, (t0 + int(k / kTileRays)) * kTileSide, int(row) * kTileSide,
                            int(k % kTileRays), rays[k]);
      const std::span<const Ray> piece(rays.data(), n);
      if (per_pixel == nullptr) {
        trace(piece, std::span(hits.data(), n), std::span<TraversalStats>());
        for (std::size_t k = 0; k < n; ++k)
          if (pixel[k] >= 0) image[std::size_t(pixel[k])] = hits[k];
      } else {
        std::vector<TraversalStats> stats(n);
        trace(piece, std::span(hits.data(), n), std::span(stats));
        for (std::size_t k = 0; k < n; ++k)
          if (pixel[k] >= 0) {
            image[std::size_t(pixel[k])] = hits[k];
            (*per_pixel)[std::size_t(pixel[k])] = stats[k];
          }
      }
    }
  });
  return image;
}

}  // namespace bvhlab
