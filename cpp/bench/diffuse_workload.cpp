#include "diffuse_workload.h"

#include <cstdio>
#include <cstdlib>
#include <span>

#include "bvhlab/trace/diffuse.h"
#include "bvhlab/trace/frame_diff.h"
#include "bvhlab/trace/trace.h"
#include "cli/exit_code.h"

namespace bvhlab::bench {

DiffuseWorkload diffuse_workload(const Prepared& homework, uint64_t n, std::string_view family,
                                 uint64_t spp, uint64_t row_stride) {
  DiffuseWorkload w;
  w.spp = spp, w.row_stride = row_stride;
  const std::span<const Hit> image = reference_image(n, family).hits;
  w.rays = diffuse_rays(homework.leaf_spheres, Camera{}, image, int(spp), int(row_stride));
  w.nearest.resize(w.rays.size());
  traversal_named("recursive").trace(homework.view(), w.rays, Query::closest, w.nearest, 2);
  w.image_rays = double(hit_pixels(image)) * double(spp);
  return w;
}

void require_nearest_hits(const std::string& variant, const DiffuseWorkload& w,
                          const TreeView& tree, const Traversal& traversal, int threads) {
  std::vector<Hit> got(w.rays.size());
  traversal.trace(tree, w.rays, Query::closest, got, threads);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < got.size(); ++i) differing += !hits_agree(w.nearest[i], got[i]);
  if (differing == 0) return;
  std::fprintf(stderr,
               "bvhlab bench: %s gives another nearest hit than the reference for %zu of %zu "
               "diffuse rays: not timed\n",
               variant.c_str(), differing, got.size());
  std::exit(int(cli::ExitCode::verification));
}

}  // namespace bvhlab::bench
