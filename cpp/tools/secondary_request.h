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

  bool any() const { return !kind.empty(); }
};

/* Declares --secondary, --spp and --secondary-traversal. */
void add_secondary_options(Options& options);

/* The request those options make, given the image's traversal and box test (whose tree the
   secondary traversal must share). Throws UsageError on an unknown kind or traversal, a
   traversal of another tree, one this CPU cannot run, an spp out of range, or --spp or
   --secondary-traversal without --secondary. */
SecondaryRequest secondary_request(const Options& options, const std::string& image_traversal,
                                   const std::string& slab);

/* Every registered traversal that can trace secondary rays (any ray batch), each name once. */
std::vector<std::string_view> secondary_traversal_names();

}  // namespace bvhlab::cli
