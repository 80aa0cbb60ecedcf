#include "embree_spheres.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "bvhlab/trace/batch.h"
#include "bvhlab/trace/primary.h"
#include "embree/stdout_capture.h"

namespace bvhlab::embree {

namespace {

// A Sphere is exactly the float4 (x, y, z, radius) vertex of RTC_GEOMETRY_TYPE_SPHERE_POINT, so
// the vertex buffer is one copy.
static_assert(sizeof(Sphere) == 4 * sizeof(float) && offsetof(Sphere, radius) == 3 * sizeof(float));

RTCBuildQuality rtc_quality(Quality quality) {
  switch (quality) {
    case Quality::low:
      return RTC_BUILD_QUALITY_LOW;
    case Quality::medium:
      return RTC_BUILD_QUALITY_MEDIUM;
    case Quality::high:
      return RTC_BUILD_QUALITY_HIGH;
  }
  return RTC_BUILD_QUALITY_MEDIUM;
}

struct GeometryRelease {
  void operator()(RTCGeometry geometry) const { rtcReleaseGeometry(geometry); }
};

/* The ray-query hint: by default (RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT) Embree's traversal is
   optimized for incoherent rays, with RTC_INTERSECT_CONTEXT_FLAG_COHERENT for coherent ones such
   as primary camera rays (Embree 3.13, rtcInitIntersectContext(3)). It changes no hit. */
RTCIntersectContext context(Coherence coherence) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = coherence == Coherence::coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT
                                               : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  return ctx;
}

const char* call_name(Query query, bool packets) {
  if (query == Query::closest) return packets ? "rtcIntersect16" : "rtcIntersect1";
  return packets ? "rtcOccluded16" : "rtcOccluded1";
}

RTCRayHit ray_hit(const Ray& ray) {
  RTCRayHit rh;
  rh.ray = {ray.origin.x, ray.origin.y, ray.origin.z, ray.tmin, ray.dir.x, ray.dir.y,
            ray.dir.z,    0.0f,         ray.tmax,     ~0u,      0,         0};
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

/* Embree's answer as ours: geomID is 0 (the one geometry) on a hit, primID the vertex index. */
Hit to_hit(unsigned geom_id, unsigned prim_id, float tfar) {
  if (geom_id == RTC_INVALID_GEOMETRY_ID) return {};
  return {tfar, prim_id, kNoHit};
}

Hit intersect1(RTCScene scene, RTCIntersectContext& ctx, const Ray& ray) {
  RTCRayHit rh = ray_hit(ray);
  rtcIntersect1(scene, &ctx, &rh);
  return to_hit(rh.hit.geomID, rh.hit.primID, rh.ray.tfar);
}

/* rtcOccluded sets tfar to -inf where the ray is occluded. */
constexpr float kOccludedTfar = -std::numeric_limits<float>::infinity();
constexpr Hit kOccludedHit{kOccludedTfar, kOccluded, kNoHit};

Hit occluded1(RTCScene scene, RTCIntersectContext& ctx, const Ray& ray) {
  RTCRay r = ray_hit(ray).ray;
  rtcOccluded1(scene, &ctx, &r);
  return r.tfar == kOccludedTfar ? kOccludedHit : Hit{};
}

/* Rays [first, first + count) of a batch into one RTCRayHit16 (hit fields only for closest),
   lanes past them and rays with tmin > tmax masked off in `valid`. */
void fill16(std::span<const Ray> rays, std::size_t first, std::size_t count, RTCRayHit16& rh,
            int* valid) {
  for (std::size_t lane = 0; lane < 16; ++lane) {
    const Ray& ray = rays[first + (lane < count ? lane : 0)];
    valid[lane] = lane < count && ray.tmin <= ray.tmax ? -1 : 0;
    rh.ray.org_x[lane] = ray.origin.x;
    rh.ray.org_y[lane] = ray.origin.y;
    rh.ray.org_z[lane] = ray.origin.z;
    rh.ray.tnear[lane] = ray.tmin;
    rh.ray.dir_x[lane] = ray.dir.x;
    rh.ray.dir_y[lane] = ray.dir.y;
    rh.ray.dir_z[lane] = ray.dir.z;
    rh.ray.time[lane] = 0.0f;
    rh.ray.tfar[lane] = ray.tmax;
    rh.ray.mask[lane] = ~0u;
    rh.ray.id[lane] = unsigned(lane);
    rh.ray.flags[lane] = 0;
    rh.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
  }
}

}  // namespace

EmbreeSpheres::EmbreeSpheres(std::span<const Sphere> spheres, const Config& config)
    : EmbreeSpheres(Device(config), spheres, config.quality) {}

EmbreeSpheres::EmbreeSpheres(const Device& device, std::span<const Sphere> spheres, Quality quality)
    : device_(device), size_(spheres.size()) {
  // Hits carry 32-bit primitive ids, and RTC_INVALID_GEOMETRY_ID is ~0u.
  if (spheres.size() >= std::numeric_limits<uint32_t>::max())
    throw std::invalid_argument("Embree: too many spheres for 32-bit primitive ids");
  const auto build = [&] {
    scene_.reset(rtcNewScene(device_.get()));
    device_.check("rtcNewScene");
    rtcSetSceneBuildQuality(scene_.get(), rtc_quality(quality));
    device_.check("rtcSetSceneBuildQuality");
    // An empty geometry is an error to Embree; no spheres is an empty scene, which misses.
    if (!spheres.empty()) {
      const std::unique_ptr<RTCGeometryTy, GeometryRelease> geometry(
          rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_SPHERE_POINT));
      device_.check("rtcNewGeometry(RTC_GEOMETRY_TYPE_SPHERE_POINT)");
      void* vertices = rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0,
                                               RTC_FORMAT_FLOAT4, sizeof(Sphere), spheres.size());
      device_.check("rtcSetNewGeometryBuffer");
      std::memcpy(vertices, spheres.data(), spheres.size_bytes());
      rtcCommitGeometry(geometry.get());
      device_.check("rtcCommitGeometry");
      rtcAttachGeometry(scene_.get(), geometry.get());  // the scene now holds a reference
      device_.check("rtcAttachGeometry");
    }
    rtcCommitScene(scene_.get());
    device_.check("rtcCommitScene");
  };
  if (device_.config().verbose) {
    stats_ = parse_tree_stats(capture_stdout(build));
  } else {
    build();
  }
}

EmbreeSpheres& EmbreeSpheres::operator=(EmbreeSpheres&& other) noexcept {
  if (this != &other) {
    scene_.reset();
    device_ = std::move(other.device_);
    scene_ = std::move(other.scene_);
    size_ = other.size_;
    stats_ = std::move(other.stats_);
  }
  return *this;
}

Hit EmbreeSpheres::trace(const Ray& ray) const {
  RTCIntersectContext ctx = context(Coherence::incoherent);
  const Hit hit = intersect1(scene_.get(), ctx, ray);
  device_.check("rtcIntersect1");
  return hit;
}

void EmbreeSpheres::trace1(std::span<const Ray> rays, Query query, std::span<Hit> hits, int threads,
                           Coherence coherence) const {
  batch1(rays, query, hits, threads, coherence);
  device_.check(call_name(query, false));
}

void EmbreeSpheres::trace16(std::span<const Ray> rays, Query query, std::span<Hit> hits,
                            int threads, Coherence coherence) const {
  batch16(rays, query, hits, threads, coherence);
  device_.check(call_name(query, true));
}

std::vector<Hit> EmbreeSpheres::image1(const Camera& camera, int threads) const {
  return image(camera, threads, &EmbreeSpheres::batch1, call_name(Query::closest, false));
}

std::vector<Hit> EmbreeSpheres::image16(const Camera& camera, int threads) const {
  return image(camera, threads, &EmbreeSpheres::batch16, call_name(Query::closest, true));
}

std::vector<Hit> EmbreeSpheres::image(const Camera& camera, int threads, BatchFn batch,
                                      const char* call) const {
  std::vector<Hit> hits =
      primary_hits(camera, threads,
                   [&](std::span<const Ray> piece, std::span<Hit> out, std::span<TraversalStats>) {
                     (this->*batch)(piece, Query::closest, out, 1, Coherence::coherent);
                   });
  device_.check(call);
  return hits;
}

void EmbreeSpheres::batch1(std::span<const Ray> rays, Query query, std::span<Hit> hits, int threads,
                           Coherence coherence) const {
  for_each_chunk(rays.size(), threads, [&](std::size_t first, std::size_t n) {
    RTCIntersectContext ctx = context(coherence);
    for (std::size_t i = first; i < first + n; ++i) {
      if (!(rays[i].tmin <= rays[i].tmax)) {
        hits[i] = {};
      } else {
        hits[i] = query == Query::closest ? intersect1(scene_.get(), ctx, rays[i])
                                          : occluded1(scene_.get(), ctx, rays[i]);
      }
    }
  });
}

void EmbreeSpheres::batch16(std::span<const Ray> rays, Query query, std::span<Hit> hits,
                            int threads, Coherence coherence) const {
  for_each_chunk(rays.size(), threads, [&](std::size_t first, std::size_t n) {
    RTCIntersectContext ctx = context(coherence);
    // rtcIntersect16 requires both the packet and its valid mask 64-byte aligned (RTCRayHit16
    // is RTC_ALIGN(64); the mask must be told).
    RTCRayHit16 rh;
    alignas(64) int valid[16];
    for (std::size_t i = first; i < first + n; i += 16) {
      const std::size_t count = std::min<std::size_t>(16, first + n - i);
      fill16(rays, i, count, rh, valid);
      if (query == Query::closest) {
        rtcIntersect16(valid, scene_.get(), &ctx, &rh);
        for (std::size_t lane = 0; lane < count; ++lane)
          hits[i + lane] = valid[lane] == 0 ? Hit{}
                                            : to_hit(rh.hit.geomID[lane], rh.hit.primID[lane],
                                                     rh.ray.tfar[lane]);
      } else {
        rtcOccluded16(valid, scene_.get(), &ctx, &rh.ray);
        for (std::size_t lane = 0; lane < count; ++lane)
          hits[i + lane] =
              valid[lane] != 0 && rh.ray.tfar[lane] == kOccludedTfar ? kOccludedHit : Hit{};
      }
    }
  });
}

}  // namespace bvhlab::embree
