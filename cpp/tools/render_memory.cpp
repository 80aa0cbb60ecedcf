#include "render_memory.h"

#include <algorithm>
#include <string>

#include "bvhlab/io/memory.h"
#include "bvhlab/pkd/pkd_tree.h"

namespace bvhlab::cli {

/* By structure: the P-k-d tree's node, and either each thread's copy of a subtree (a byte a
   sphere, at most a whole copy) or, after the build, its radius where they differ; the homework
   tree's slot and leaf sphere; a BVH's input boxes, builder's scratch, nodes (up to two a sphere
   with leaves of one), ids, leaf spheres and 8-wide copy; Embree's scene copy and its own tree,
   allowed generously. */
uint64_t bytes_per_sphere(const RenderRequest& r) {
  if (r.embree) return 16 + 112;
  if (r.pkd_builder != nullptr)
    return sizeof(PkdNode) + std::max<uint64_t>(sizeof(float), uint64_t(std::min(r.threads, 16)));
  if (r.bvh_builder != nullptr)
    return 24 + r.bvh_builder->scratch_bytes_per_prim + 64 + 4 + 16 + 40;
  return kCompleteTreeBytesPerSphere;
}

void check_render_memory(const RenderRequest& r) {
  const uint64_t secondary_rays =
      uint64_t(r.camera.width) * uint64_t(r.camera.height) * uint64_t(r.secondary.spp);
  const uint64_t needed =
      estimate_render_bytes(r.spheres, bytes_per_sphere(r), r.camera.width, r.camera.height,
                            r.counts) +
      secondary_rays * (sizeof(Ray) + 2 * sizeof(Hit) + (r.counts ? sizeof(TraversalStats) : 0));
  const auto available = available_memory_bytes();
  if (available && needed > *available)
    throw Failure(ExitCode::out_of_memory,
                  "--spheres " + std::to_string(r.spheres) + " needs about " +
                      std::to_string(needed >> 20) + " MiB, but only " +
                      std::to_string(*available >> 20) + " MiB are available");
}

}  // namespace bvhlab::cli
