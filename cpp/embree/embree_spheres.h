#pragma once
// Intel Embree 3 over the same spheres, as a baseline: its BVH (one RTC_GEOMETRY_TYPE_SPHERE_POINT
// geometry, a float4 x, y, z, radius vertex a sphere) traced with the same camera rays.
// Embree intersects spheres with its own float code, so at silhouettes a pixel may differ.

#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "bvhlab/geom/camera.h"
#include "bvhlab/geom/hit.h"
#include "bvhlab/geom/ray.h"
#include "bvhlab/geom/sphere.h"
#include "bvhlab/trace/batch_fn.h"
#include "embree/embree_device.h"
#include "embree/embree_stats.h"

namespace bvhlab::embree {

/* What a batch's rays are, for the ray-query hint that picks Embree's traversal algorithm
   (RTC_INTERSECT_CONTEXT_FLAG_COHERENT or _INCOHERENT, the default; Embree 3.13,
   rtcInitIntersectContext(3)): coherent only for primary rays in the image's tile order
   (bvhlab/trace/primary.h). No hit depends on it. */
enum class Coherence : uint8_t { incoherent, coherent };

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
     misses. Embree's errors are checked once, after the batch: a failure throws
     std::runtime_error. */
  void trace1(std::span<const Ray> rays, Query query, std::span<Hit> hits, int threads,
              Coherence coherence = Coherence::incoherent) const;
  /* The same by rtcIntersect16 or rtcOccluded16, 16 consecutive rays a packet (the last may be
     short); rays with tmin > tmax are masked off. */
  void trace16(std::span<const Ray> rays, Query query, std::span<Hit> hits, int threads,
               Coherence coherence = Coherence::incoherent) const;
  /* The nearest hit of every pixel, row by row from the top, by rtcIntersect1 or rtcIntersect16:
     primary.h's batch, coherent, made and traced a piece at a time on `threads` threads, the
     errors checked once, after the whole image. */
  std::vector<Hit> image1(const Camera& camera, int threads) const;
  std::vector<Hit> image16(const Camera& camera, int threads) const;

  /* Embree's statistics of the tree, if built on a verbose device (Config::verbose). */
  const std::optional<TreeStats>& stats() const { return stats_; }
  std::size_t size() const { return size_; }

 private:
  /* trace1 and trace16 without the error check, which their callers make once a batch. */
  using BatchFn = void (EmbreeSpheres::*)(std::span<const Ray>, Query, std::span<Hit>, int,
                                          Coherence) const;
  void batch1(std::span<const Ray> rays, Query query, std::span<Hit> hits, int threads,
              Coherence coherence) const;
  void batch16(std::span<const Ray> rays, Query query, std::span<Hit> hits, int threads,
               Coherence coherence) const;
  std::vector<Hit> image(const Camera& camera, int threads, BatchFn batch, const char* call) const;

  struct SceneRelease {
    void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
  };

  Device device_;
  std::unique_ptr<RTCSceneTy, SceneRelease> scene_;
  std::size_t size_ = 0;
  std::optional<TreeStats> stats_;
};

}  // namespace bvhlab::embree
