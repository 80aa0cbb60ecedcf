#pragma once
// bvhlab-render's secondary rays: made from the image's hits before the clock starts, traced by
// the requested traversal on the same tree, checked against the counting trace where there is
// one, and reported.

#include <cstdint>
#include <vector>

#include "accel.h"
#include "bvhlab/io/json.h"
#include "render_request.h"

namespace bvhlab::cli {

struct SecondaryResult {
  uint64_t rays = 0;
  double seconds = 0;    /* the secondary trace alone */
  uint64_t hits = 0;     /* rays that hit (diffuse) or that are occluded (occlusion) */
  uint64_t checksum = 0; /* sum over the rays of the hit sphere's index + 1 (diffuse) */
  bool counted = false;
  TraversalStats work; /* summed over the rays, where counted */
  /* Per pixel, row by row from the top: the share of its rays not occluded (occlusion; NaN
     where the primary ray missed), and the mean box tests of its rays (where counted). */
  std::vector<float> unoccluded;
  std::vector<uint32_t> box_tests;
};

/* Traces r.secondary's rays from `frame` (the image, Hit.leaf indexing accel.leaf_spheres()).
   Throws Failure(verification) when the counting trace disagrees with the timed one. */
SecondaryResult trace_secondary(const RenderRequest& r, const Accel& accel, const Frame& frame);

/* The report's secondary_* fields: null where no secondary rays were asked for. */
void add_secondary_json(JsonObject& json, const RenderRequest& r, const SecondaryResult& s);

}  // namespace bvhlab::cli
