#include "secondary_trace.h"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <string>

#include "bvhlab/trace/diffuse.h"
#include "bvhlab/trace/traversals.h"

namespace bvhlab::cli {

namespace {

using Clock = std::chrono::steady_clock;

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

}  // namespace

SecondaryResult trace_secondary(const RenderRequest& r, const Accel& accel, const Frame& frame) {
  const Traversal& traversal = *find_traversal(r.secondary.traversal, r.slab);
  const std::vector<Ray> rays =
      diffuse_rays(accel.leaf_spheres(), r.camera, frame.hits, r.secondary.spp);
  std::vector<Hit> hits(rays.size());
  const auto start = Clock::now();
  accel.trace_rays(traversal, rays, r.secondary.query, hits, r.threads);
  SecondaryResult s;
  s.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  s.rays = rays.size();
  for (const Hit& h : hits) {
    if (h.prim == kNoHit) continue;
    ++s.hits;
    if (r.secondary.query == Query::closest) s.checksum += uint64_t(h.prim) + 1;
  }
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
