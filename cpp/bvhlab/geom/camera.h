#pragma once
// The pinhole camera of every image: at (0.5, 0.5, -1.5) looking along +z, up +y, 40 degrees of
// vertical field of view.

#include <cmath>
#include <numbers>

#include "bvhlab/geom/ray.h"

namespace bvhlab {

struct Camera {
  int width = 512;
  int height = 512;
  Vec3 eye{0.5f, 0.5f, -1.5f};
  /* tan(20 degrees), computed in double and rounded once. */
  float tan_half = float(std::tan(20.0 * std::numbers::pi / 180.0));

  /* The ray through the centre of pixel (x, y); y = 0 is the top row. */
  Ray primary_ray(int x, int y) const {
    const float w = float(width), h = float(height);
    const float px = (2.0f * ((float(x) + 0.5f) / w) - 1.0f) * tan_half * (w / h);
    const float py = (1.0f - 2.0f * ((float(y) + 0.5f) / h)) * tan_half;
    return Ray{eye, normalize({px, py, 1.0f})};
  }
};

}  // namespace bvhlab
