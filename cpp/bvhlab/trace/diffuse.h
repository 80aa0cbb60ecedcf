#pragma once
// Diffuse secondary rays: what a renderer traces after the primary image, incoherent where the
// primary rays were coherent. From every pixel whose primary ray hit a sphere, in row-major pixel
// order, `spp` rays leave the hit point cosine-weighted about the outward normal: directions by
// Malley's method (a uniform point of the unit disc lifted to the hemisphere), into the
// orthonormal basis of Duff et al., "Building an Orthonormal Basis, Revisited" (JCGT 2017). The
// two uniforms of each ray, u1 then u2, come from one SplitMix64 seeded kDiffuseSeed through the
// scene's float conversion, so any implementation that follows these steps in float without
// contractions makes the same rays, given the same std::cos, std::sin and std::cbrt (the C
// library need not round those correctly: another one may differ in a last bit).

#include <cstdint>
#include <span>
#include <vector>

#include "bvhlab/geom/camera.h"
#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/trace/leaf_spheres.h"

namespace bvhlab {

inline constexpr uint64_t kDiffuseSeed = 777;

/* The outward unit normal at `p` on `s`: (p - c) / r, then scaled by 1 / |that|. */
Vec3 outward_normal(const Sphere& s, Vec3 p);

/* The unit direction of local (sqrt(u2) cos phi, sqrt(u2) sin phi, sqrt(1 - u2)), phi = 2 pi u1,
   about the unit normal n. */
Vec3 cosine_direction(Vec3 n, float u1, float u2);

/* How far a ray leaves its sphere: e = 1e-3 min(r, 0.25 / cbrt(N)) (r the sphere's radius,
   scene_radius 0.25 / cbrt(N)), but at least 2^-22 (max |centre coordinate| + r), a few float
   spacings of the sphere test's o - c. Below that the origin is on or inside its sphere in
   float, and the rays hit the sphere they leave, at t = 0 or just after, depending on whether
   a traversal tests it at all: the ground sphere (r = 1000, e = 2.5e-6 at N = 10^6) is the case.
   No sphere of the uniform scene up to N = 10^9 reaches the floor. */
float origin_offset(const Sphere& s, float scene_radius);

/* The diffuse rays of one image: `image` holds the primary hits row by row from the top (trace.h's
   Frame) of `camera`'s rays, each hit's sphere leaf_spheres[Hit::leaf] (the traversal's own
   order; every sphere of the scene is there, so N is its size). Ray origins are the hit point
   moved origin_offset along the normal, with the interval [0, inf). spp >= 1. With row_stride > 1,
   only the rays from rows y % row_stride == 0: the very rays the whole image has there (the
   uniforms of the rows between are drawn and dropped), a systematic sample of a render too long to
   time whole. */
std::vector<Ray> diffuse_rays(const LeafSpheres& leaf_spheres, const Camera& camera,
                              std::span<const Hit> image, int spp, int row_stride = 1);

}  // namespace bvhlab
