#pragma once
// What one bvhlab-render run is asked to do, parsed and checked in full before any work starts.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/geom/camera.h"
#include "bvhlab/homework/build.h"
#include "bvhlab/homework/traverse.h"
#include "bvhlab/io/atomic_file.h"
#include "bvhlab/pkd/build.h"
#include "bvhlab/scene/scene_family.h"
#include "cli/options.h"
#include "secondary_request.h"

namespace bvhlab::cli {

struct RenderRequest {
  const SceneFamily* scene;
  uint64_t spheres;
  uint64_t seed;
  Camera camera;
  std::string builder_name;
  const BuilderInfo* builder = nullptr;        /* the homework's tree and its variants, or */
  const BvhBuilderInfo* bvh_builder = nullptr; /* an explicit BVH, or */
  const PkdBuilderInfo* pkd_builder = nullptr; /* the P-k-d tree, or */
  bool embree = false;                         /* Intel Embree */
  BuildConfig config;
  BvhConfig bvh_config;
  std::string cutoff_from; /* "option", "tuned" or "default" */
  std::string traversal;   /* a name of traverse.h's, binary or wide8*, or rtcIntersect1/16 */
  std::string slab;
  int threads;
  bool counts;
  std::string out, heatmap, hierarchy;
  std::vector<int> levels;
  SecondaryRequest secondary;
};

/* The options bvhlab-render takes, with their defaults, and the help text's account of the JSON
   it prints and of its exit statuses. Reads no file: the tuned cutoff is only named. */
std::unique_ptr<Options> render_options();

/* The request the parsed options make, the cutoff from the tuned file (io/tuned.h) where no
   --cutoff is given. Throws UsageError naming the first problem (an unknown name, a number out
   of range, an option that does not apply to the tree asked for, an output path that is no
   image or names the file another does, a tuned file that is wrong), a Failure
   with ExitCode::io for an output that cannot be written (its directory, its target) or a
   report that cannot (stdout closed) or an unreadable tuned file, and one with
   ExitCode::out_of_memory for a run that needs more memory than is available. */
RenderRequest render_request(const Options& options);

/* The files the request writes, each with the option that names it: --out, --heatmap,
   --hierarchy, --ao, --secondary-heatmap, in that order, those given. */
std::vector<OutputRequest> render_outputs(const RenderRequest& r);

/* The scenes, builders, traversals and box tests there are, and the most spheres --spheres
   takes, as one JSON object. */
std::string list_json();

}  // namespace bvhlab::cli
