#include "bvhlab/trace/primary.h"

#include <gtest/gtest.h>

#include <bit>
#include <vector>

namespace bvhlab {
namespace {

// Not whole tiles either way (10 = 2 * 4 + 2, 7 = 4 + 3), so the padding shows.
TEST(PrimaryBatch, SixteenConsecutiveRaysAreATileAndEveryPixelIsOneRay) {
  Camera camera;
  camera.width = 10;
  camera.height = 7;
  std::vector<std::ptrdiff_t> pixels;
  const std::vector<Ray> rays = primary_rays(camera, &pixels);
  ASSERT_EQ(rays.size(), std::size_t(3 * 2 * kTileRays));
  std::vector<int> seen(std::size_t(camera.width) * camera.height, 0);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const std::size_t tile = k / kTileRays, lane = k % kTileRays;
    const int x = int(tile % 3) * kTileSide + int(lane) % kTileSide;
    const int y = int(tile / 3) * kTileSide + int(lane) / kTileSide;
    const bool inside = x < camera.width && y < camera.height;
    if (!inside) {
      EXPECT_EQ(pixels[k], -1) << k;
      EXPECT_GT(rays[k].tmin, rays[k].tmax) << "padding must be an empty interval, ray " << k;
      continue;
    }
    ASSERT_EQ(pixels[k], std::ptrdiff_t(y) * camera.width + x) << k;
    ++seen[std::size_t(pixels[k])];
    const Ray want = camera.primary_ray(x, y);
    EXPECT_TRUE(rays[k].dir.x == want.dir.x && rays[k].dir.y == want.dir.y &&
                rays[k].dir.z == want.dir.z && rays[k].tmin == want.tmin &&
                rays[k].tmax == want.tmax)
        << k;
  }
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 1) << "pixel " << i;
}

// The frame's pieces carry each ray to its own pixel, whatever the thread count, and report
// each ray's work at its pixel.
TEST(PrimaryBatch, HitsAndWorkGoBackToTheirPixels) {
  Camera camera;
  camera.width = 300;  // more tiles across than one piece holds
  camera.height = 9;
  const auto label = [&](std::span<const Ray> rays, std::span<Hit> hits,
                         std::span<TraversalStats> stats) {
    for (std::size_t k = 0; k < rays.size(); ++k) {
      // A hit that names the ray: its direction's x and y.
      hits[k] = {rays[k].dir.x, std::bit_cast<uint32_t>(rays[k].dir.y), kNoHit};
      if (!stats.empty()) stats[k].box_tests = uint64_t(rays[k].dir.x * 1e6f + 1e6f);
    }
  };
  for (const int threads : {1, 3}) {
    std::vector<TraversalStats> work;
    const std::vector<Hit> image = primary_hits(camera, threads, label, &work);
    ASSERT_EQ(image.size(), std::size_t(300 * 9));
    for (int y = 0; y < camera.height; ++y)
      for (int x = 0; x < camera.width; ++x) {
        const std::size_t i = std::size_t(y) * camera.width + x;
        const Vec3 dir = camera.primary_ray(x, y).dir;
        const float dx = dir.x;
        ASSERT_EQ(image[i].t, dx) << x << "," << y;
        ASSERT_EQ(image[i].prim, std::bit_cast<uint32_t>(dir.y)) << x << "," << y;
        ASSERT_EQ(work[i].box_tests, uint64_t(dx * 1e6f + 1e6f)) << x << "," << y;
      }
  }
}

}  // namespace
}  // namespace bvhlab
