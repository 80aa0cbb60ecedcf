#pragma once
// Intel Embree 3 over the same spheres, as a baseline: its BVH (one RTC_GEOMETRY_TYPE_SPHERE_POINT
// geometry, a float4 x, y, z, radius vertex a sphere) traced with the same camera rays.
// Embree intersects spheres with its own float code, so at silhouettes a pixel may differ.

#include <embree3/rtcore.h>

#include <memory>
#include <optional>
#include <span>

#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/trace/batch_fn.h"
#include "embree/embree_device.h"
#include "embree/embree_stats.h"

namespace bvhlab::embree {

/* An Embree scene built over a copy of the spheres: move-only, it owns its RTCScene and shares
   the device it was built on. */
class EmbreeSpheres {
 public:
  /* Builds on a device of its own, made from `config`. */
  explicit EmbreeSpheres(std::span<const Sphere> spheres, const Config& config = {});
  /* Builds on `device` (whose threads and verbosity apply) with this quality: for timing builds
     without timing rtcNewDevice, which starts Embree's thread pool. */
  EmbreeSpheres(const Device& device, std::span<const Sphere> spheres, Quality quality);

  EmbreeSpheres(EmbreeSpheres&&) noexcept = default;
  /* Releases this scene before the device it was made on, then takes the other's. */
  EmbreeSpheres& operator=(EmbreeSpheres&& other) noexcept;

  /* The nearest hit by rtcIntersect1; Hit.prim is the sphere's index in the span built over,
     Hit.leaf is kNoHit. Throws std::runtime_error if Embree reports an error. */
  Hit trace(const Ray& ray) const;
  /* A batch (bvhlab's batch_fn.h) by rtcIntersect1, or rtcOccluded1 for Query::any (whose hits
     are prim kOccluded, t -inf), one ray at a time on `threads` threads; a ray with tmin > tmax
     misses. Primary rays are coherent: the context says so (a hint that changes no hit). */
  void trace1(std::span<const Ray> rays, Query query, std::span<Hit> hits, int threads) const;
  /* The same by rtcIntersect16 or rtcOccluded16, 16 consecutive rays a packet (the last may be
     short); rays with tmin > tmax are masked off. */
  void trace16(std::span<const Ray> rays, Query query, std::span<Hit> hits, int threads) const;

  /* Embree's statistics of the tree, if built on a verbose device (Config::verbose). */
  const std::optional<TreeStats>& stats() const { return stats_; }
  std::size_t size() const { return size_; }

 private:
  struct SceneRelease {
    void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
  };

  Device device_;
  std::unique_ptr<RTCSceneTy, SceneRelease> scene_;
  std::size_t size_ = 0;
  std::optional<TreeStats> stats_;
};

}  // namespace bvhlab::embree
