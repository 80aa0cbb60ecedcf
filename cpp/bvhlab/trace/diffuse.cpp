#include "bvhlab/trace/diffuse.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bvhlab/geom/rng.h"
#include "bvhlab/scene/scene.h"
#include "bvhlab/trace/trace.h"

namespace bvhlab {

Vec3 outward_normal(const Sphere& s, Vec3 p) {
  const Vec3 d = p - s.center;
  const Vec3 n{d.x / s.radius, d.y / s.radius, d.z / s.radius};
  return (1.0f / std::sqrt(dot(n, n))) * n;
}

Vec3 cosine_direction(Vec3 n, float u1, float u2) {
  const float phi = 6.2831853f * u1;
  const float r = std::sqrt(u2);
  const float lx = r * std::cos(phi), ly = r * std::sin(phi), lz = std::sqrt(1.0f - u2);
  // Duff et al. 2017, listing 3: no branch but the sign, no singularity but n.z = -0.
  const float s = std::copysign(1.0f, n.z);
  const float a = -1.0f / (s + n.z);
  const float b = n.x * n.y * a;
  const Vec3 b1{1.0f + s * n.x * n.x * a, s * b, -s * n.x};
  const Vec3 b2{b, s + n.y * n.y * a, -n.y};
  return (lx * b1 + ly * b2) + lz * n;
}

float origin_offset(const Sphere& s, float scene_radius) {
  const float coordinates =
      std::max({std::abs(s.center.x), std::abs(s.center.y), std::abs(s.center.z)}) + s.radius;
  return std::max(1e-3f * std::min(s.radius, scene_radius), std::ldexp(coordinates, -22));
}

std::vector<Ray> diffuse_rays(const LeafSpheres& leaf_spheres, const Camera& camera,
                              std::span<const Hit> image, int spp, int row_stride) {
  if (spp < 1) throw std::invalid_argument("diffuse rays: spp must be at least 1");
  if (row_stride < 1) throw std::invalid_argument("diffuse rays: row_stride must be at least 1");
  if (image.size() != std::size_t(camera.width) * std::size_t(camera.height))
    throw std::invalid_argument("diffuse rays: the image does not match the camera");
  const float scene_radius = uniform_radius(leaf_spheres.size());
  std::vector<Ray> rays;
  rays.reserve(hit_pixels(image) * std::size_t(spp) / std::size_t(row_stride));
  SplitMix64 rng(kDiffuseSeed);
  for (int y = 0; y < camera.height; ++y) {
    const bool kept = y % row_stride == 0;
    for (int x = 0; x < camera.width; ++x) {
      const Hit& h = image[std::size_t(y) * std::size_t(camera.width) + std::size_t(x)];
      if (h.prim == kNoHit) continue;
      if (!kept) {
        for (int k = 0; k < 2 * spp; ++k) rng.next_float();
        continue;
      }
      if (h.leaf >= leaf_spheres.size())
        throw std::logic_error("diffuse rays: a primary hit names no sphere of the tree");
      const Sphere s = leaf_spheres[h.leaf];
      const Ray primary = camera.primary_ray(x, y);
      const Vec3 p = primary.origin + h.t * primary.dir;
      const Vec3 n = outward_normal(s, p);
      const Vec3 origin = p + origin_offset(s, scene_radius) * n;
      for (int k = 0; k < spp; ++k) {
        const float u1 = rng.next_float();
        const float u2 = rng.next_float();
        rays.push_back(Ray{origin, cosine_direction(n, u1, u2)});
      }
    }
  }
  return rays;
}

}  // namespace bvhlab
