#include "image.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <vector>

#include "atomic_file.h"

namespace bvhlab {

namespace {

/* A bright, well-spread colour for index i: golden-ratio hue steps (HSV, s = 0.6, v = 1). */
Vec3 index_colour(uint32_t i) {
  const float hue = float(std::fmod(double(i) * 0.6180339887498949, 1.0)) * 6.0f;
  const int sector = int(hue) % 6;
  const float f = hue - float(int(hue)), s = 0.6f;
  const float p = 1.0f - s, q = 1.0f - s * f, t = 1.0f - s * (1.0f - f);
  switch (sector) {
    case 0: return {1, t, p};
    case 1: return {q, 1, p};
    case 2: return {p, 1, t};
    case 3: return {p, q, 1};
    case 4: return {t, p, 1};
    default: return {1, p, q};
  }
}

std::string write_buffer(const std::filesystem::path& path, const OIIO::ImageBuf& image) {
  return write_atomically(path, [&](const std::filesystem::path& tmp) {
    return image.write(tmp.string(), OIIO::TypeDesc::UINT8);
  });
}

}  // namespace

std::string write_render(const std::filesystem::path& path, const Frame& frame,
                         std::span<const Sphere> leaf_spheres, const Camera& camera) {
  OIIO::ImageBuf image(OIIO::ImageSpec(frame.width, frame.height, 3, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const Hit& hit = frame.hits[std::size_t(y) * frame.width + x];
      Vec3 rgb{0.08f, 0.08f, 0.1f};
      if (hit.prim != kNoHit) {
        const Ray ray = camera.primary_ray(x, y);
        const Sphere& s = leaf_spheres[hit.leaf];
        const Vec3 normal = (1.0f / s.radius) * (ray.origin + hit.t * ray.dir - s.center);
        const float light = 0.15f + 0.85f * std::max(0.0f, -dot(normal, ray.dir));
        rgb = light * index_colour(hit.prim);
      }
      const float pixel[3] = {rgb.x, rgb.y, rgb.z};
      image.setpixel(x, y, pixel);
    }
  }
  return write_buffer(path, image);
}

std::string write_heatmap(const std::filesystem::path& path, std::span<const uint32_t> counts,
                          int width, int height, uint32_t scale_max) {
  if (scale_max == 0 && !counts.empty()) {
    std::vector<uint32_t> sorted(counts.begin(), counts.end());
    const auto at = sorted.begin() + std::ptrdiff_t(double(sorted.size() - 1) * 0.995);
    std::nth_element(sorted.begin(), at, sorted.end());
    scale_max = *at;
  }
  scale_max = std::max(1u, scale_max);
  OIIO::ImageBuf values(OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float v = std::min(1.0f, float(counts[std::size_t(y) * width + x]) / float(scale_max));
      values.setpixel(x, y, &v);
    }
  return write_buffer(path, OIIO::ImageBufAlgo::color_map(values, 0, "inferno"));
}

}  // namespace bvhlab
