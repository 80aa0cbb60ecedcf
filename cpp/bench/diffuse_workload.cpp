#include "diffuse_workload.h"

#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>

#include "args.h"
#include "bvhlab/trace/diffuse.h"
#include "bvhlab/trace/frame_diff.h"
#include "bvhlab/trace/trace.h"
#include "cli/exit_code.h"

namespace bvhlab::bench {
namespace {

bool same_sphere(const Sphere& a, const Sphere& b) {
  return a.center.x == b.center.x && a.center.y == b.center.y && a.center.z == b.center.z &&
         a.radius == b.radius;
}

}  // namespace

DiffuseWorkload diffuse_workload(const Prepared& homework, uint64_t n, std::string_view family,
                                 uint64_t spp, uint64_t row_stride) {
  DiffuseWorkload w;
  w.spp = spp, w.row_stride = row_stride;
  const std::span<const Hit> image = reference_image(n, family).hits;
  const std::span<const Sphere> spheres = scene_of(n, family).spheres;
  for (const Hit& h : image)
    if (h.prim != kNoHit && (h.prim >= spheres.size() || h.leaf >= homework.leaf_spheres.size() ||
                             !same_sphere(homework.leaf_spheres[h.leaf], spheres[h.prim])))
      usage_error("the diffuse rays at N=" + std::to_string(n) + ", scene " + std::string(family) +
                  " were asked of another tree than the reference image's");
  w.rays = diffuse_rays(homework.leaf_spheres, Camera{}, image, int(spp), int(row_stride));
  if (w.rays.empty())
    usage_error("--row_stride " + std::to_string(row_stride) + " keeps no hit pixel at N=" +
                std::to_string(n) + ", scene " + std::string(family) + ": no diffuse ray to time");
  w.nearest.resize(w.rays.size());
  // On two threads: the reference's answers are the same on any.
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
