#pragma once
// The secondary rays an experiment times: the diffuse rays of one family's reference image
// (trace/diffuse.h), made once before any clock starts, and the reference's nearest hits to
// them, which every timed line must give first.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "prepared.h"

namespace bvhlab::bench {

struct DiffuseWorkload {
  uint64_t spp = 0;
  uint64_t row_stride = 1; /* the rays of rows y % row_stride == 0 only */
  std::vector<Ray> rays;
  std::vector<Hit> nearest; /* the homework tree's recursive traversal's */
  double image_rays = 0;    /* of the whole image: spp a hit pixel */
};

/* From the reference image of scene_of(n, family), whose hits name the leaves of the default
   homework tree: `homework` must be that tree (prepare(n, "homework", {}, family)). A usage
   error, exit status 2, when it is not, or when the rows kept hold no hit pixel. */
DiffuseWorkload diffuse_workload(const Prepared& homework, uint64_t n, std::string_view family,
                                 uint64_t spp, uint64_t row_stride = 1);

/* Exits with status 3 unless the traversal on `threads` threads gives the reference's nearest
   hit to every ray, sphere and t bit for bit: a line that answers otherwise is never timed.
   Every traversal answers alike on any thread count (the registry tests), so a check on two
   threads vouches for a timing on one, in half the time. */
void require_nearest_hits(const std::string& variant, const DiffuseWorkload& w,
                          const TreeView& tree, const Traversal& traversal, int threads);

}  // namespace bvhlab::bench
