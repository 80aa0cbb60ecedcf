#pragma once
// What bvhlab-render traces after the primary image, if anything: the diffuse rays of
// bvhlab/trace/diffuse.h, asked their closest hit (diffuse) or only whether anything is in the
// way (occlusion), through a traversal of the same tree as the image's.

#include <string>
#include <vector>

#include "bvhlab/trace/batch.h"
#include "cli/options.h"

namespace bvhlab::cli {

struct SecondaryRequest {
  std::string kind; /* "diffuse", "occlusion", or "" for none */
  Query query = Query::closest;
  int spp = 0;           /* rays a hit pixel */
  std::string traversal; /* a registered name, of the image's traversal's tree kind */
  std::string ao;        /* --ao: the ambient-occlusion image to write, or "" */
  std::string heatmap;   /* --secondary-heatmap: box tests per diffuse ray, per pixel, or "" */

  bool any() const { return !kind.empty(); }
};

/* Declares --secondary, --spp, --secondary-traversal, --ao and --secondary-heatmap. */
void add_secondary_options(Options& options);

/* The request those options make, given the image's traversal and box test (whose tree the
   secondary traversal must share) and whether the run counts. Throws UsageError on an unknown
   kind or traversal, a traversal of another tree, one this CPU cannot run, an spp out of
   range, an option of the secondary rays without --secondary, --ao without occlusion rays,
   --secondary-heatmap without a count. */
SecondaryRequest secondary_request(const Options& options, const std::string& image_traversal,
                                   const std::string& slab, bool counts);

/* Every registered traversal that can trace secondary rays (any ray batch), each name once. */
std::vector<std::string_view> secondary_traversal_names();

}  // namespace bvhlab::cli
