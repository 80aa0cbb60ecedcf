#include "secondary_trace.h"

#include <cmath>
#include <cstddef>
#include <span>
#include <string>

#include "bvhlab/trace/diffuse.h"
#include "bvhlab/trace/trace.h"
#include "bvhlab/trace/traversals.h"
#include "clock.h"

namespace bvhlab::cli {

namespace {

/* The first ray whose two answers differ, or -1: for occlusion only the flag is the answer. */
std::ptrdiff_t first_difference(std::span<const Hit> a, std::span<const Hit> b, Query query) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool same = query == Query::any
                          ? (a[i].prim != kNoHit) == (b[i].prim != kNoHit)
                          : a[i].prim == b[i].prim && (a[i].prim == kNoHit || a[i].t == b[i].t);
    if (!same) return std::ptrdiff_t(i);
  }
  return -1;
}

/* What each pixel's spp consecutive rays (the hit pixels' in row-major order, as diffuse_rays
   makes them) come to: `per_pixel(pixel, first ray)` for each pixel that has rays. */
template <class Fn>
void for_each_hit_pixel(std::span<const Hit> image, int spp, Fn&& per_pixel) {
  std::size_t ray = 0;
  for (std::size_t pixel = 0; pixel < image.size(); ++pixel) {
    if (image[pixel].prim == kNoHit) continue;
    per_pixel(pixel, ray);
    ray += std::size_t(spp);
  }
}

}  // namespace

SecondaryResult trace_secondary(const RenderRequest& r, const Accel& accel, const Frame& frame) {
  const Traversal& traversal = *find_traversal(r.secondary.traversal, r.slab);
  const int spp = r.secondary.spp;
  const std::vector<Ray> rays = diffuse_rays(accel.leaf_spheres(), r.camera, frame.hits, spp);
  std::vector<Hit> hits(rays.size());
  const auto start = Clock::now();
  accel.trace_rays(traversal, rays, r.secondary.query, hits, r.threads);
  SecondaryResult s;
  s.seconds = seconds_since(start);
  s.rays = rays.size();
  s.hits = hit_pixels(hits);
  if (r.secondary.query == Query::closest) s.checksum = checksum(hits);
  if (r.counts && traversal.counts()) {
    std::vector<Hit> counted(rays.size());
    std::vector<TraversalStats> stats(rays.size());
    accel.trace_rays_counted(traversal, rays, r.secondary.query, counted, stats, r.threads);
    if (const std::ptrdiff_t i = first_difference(hits, counted, r.secondary.query); i >= 0)
      throw Failure(ExitCode::verification,
                    "the counted secondary trace disagrees with the timed one at ray " +
                        std::to_string(i) + " of " + std::to_string(rays.size()));
    s.counted = true;
    for (const TraversalStats& w : stats) s.work += w;
    if (!r.secondary.heatmap.empty()) {
      s.box_tests.assign(frame.hits.size(), 0);
      for_each_hit_pixel(frame.hits, spp, [&](std::size_t pixel, std::size_t first) {
        uint64_t sum = 0;
        for (std::size_t k = first; k < first + std::size_t(spp); ++k) sum += stats[k].box_tests;
        s.box_tests[pixel] = uint32_t((sum + uint64_t(spp) / 2) / uint64_t(spp));
      });
    }
  }
  if (!r.secondary.ao.empty()) {
    s.unoccluded.assign(frame.hits.size(), std::nanf(""));
    for_each_hit_pixel(frame.hits, spp, [&](std::size_t pixel, std::size_t first) {
      int open = 0;
      for (std::size_t k = first; k < first + std::size_t(spp); ++k)
        open += hits[k].prim == kNoHit ? 1 : 0;
      s.unoccluded[pixel] = float(open) / float(spp);
    });
  }
  return s;
}

void add_secondary_json(JsonObject& json, const RenderRequest& r, const SecondaryResult& s) {
  if (!r.secondary.any()) {
    for (const char* key :
         {"secondary", "spp", "secondary_traversal", "secondary_rays", "secondary_seconds",
          "secondary_hits", "secondary_checksum", "secondary_box_tests_per_ray"})
      json.null(key);
    return;
  }
  const double none = std::nan("");
  const double rays = double(s.rays);
  json.add("secondary", r.secondary.kind).add("spp", r.secondary.spp);
  json.add("secondary_traversal", r.secondary.traversal).add("secondary_rays", s.rays);
  json.add("secondary_seconds", s.seconds).add("secondary_hits", s.hits);
  if (r.secondary.query == Query::closest)
    json.add("secondary_checksum", s.checksum);
  else
    json.null("secondary_checksum");
  json.add("secondary_box_tests_per_ray",
           s.counted && s.rays > 0 ? double(s.work.box_tests) / rays : none);
}

}  // namespace bvhlab::cli
