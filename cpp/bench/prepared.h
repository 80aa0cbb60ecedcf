#pragma once
// Scenes and trees that several benchmarks share, made once, plus the reference image each
// variant must reproduce before it may be timed.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/bvh/traverse.h"
#include "bvhlab/homework/build.h"
#include "bvhlab/pkd/build.h"
#include "bvhlab/scene/scene.h"
#include "bvhlab/trace/trace.h"
#include "bvhlab/trace/traversals.h"

namespace bvhlab::bench {

/* A tree over a scene and the leaf-ordered spheres the traversals read. The spheres in scene
   order are scene_of's: `scene` keeps only the seed. */
struct Prepared {
  Scene scene;
  CompleteTree tree;
  Buffer<Sphere> leaf_spheres;

  SceneView view() const { return {tree.nodes, leaf_spheres}; }
};

/* The scene of n spheres of a family (scene_family.h; the default seed), made once per (n,
   family). Every function here takes the family last, the homework's "uniform" by default. */
const Scene& scene_of(uint64_t n, std::string_view family = "uniform");

/* The boxes of a scene's spheres, in scene order: every builder's input. */
void fill_slots(const Scene& scene, std::span<Node> slots, int threads = 1);

/* Builds `builder` over scene_of(n, family); not cached. */
Prepared prepare(uint64_t n, std::string_view builder, const BuildConfig& config = {},
                 std::string_view family = "uniform");

/* An explicit BVH over scene_of(n, family) and its leaf-ordered spheres. */
struct PreparedBvh {
  Bvh bvh;
  std::vector<Sphere> leaf_spheres;

  BvhView view() const { return {bvh.nodes, bvh.prim_ids, leaf_spheres}; }
};

/* Builds `builder` over scene_of(n, family); not cached. */
PreparedBvh prepare_bvh(uint64_t n, const BvhBuilderInfo& builder, const BvhConfig& config = {},
                        std::string_view family = "uniform");

/* The P-k-d tree over scene_of(n, family), built on `threads` threads; not cached. */
PkdTree prepare_pkd(uint64_t n, const PkdBuilderInfo& builder, std::string_view family = "uniform",
                    int threads = 1);

/* The reference image at n, every pixel's sphere and t: the homework tree, recursive traversal
   and Williams test, itself checked against double-precision brute force on a sample of pixels.
   Made once per (n, family) and kept (12 bytes a pixel). Exits with status 3 if the sample
   disagrees. */
const Frame& reference_image(uint64_t n, std::string_view family = "uniform");

/* Exits with status 3 unless every pixel of `frame` has the reference image's sphere and t bit
   for bit (every bvhlab traversal does the reference's float arithmetic): a variant that gives
   another image is never timed. The one line names `variant`, n, the count of differing pixels
   and the first of them. */
void require_reference_image(std::string_view variant, uint64_t n, const Frame& frame,
                             std::string_view family = "uniform");

/* The named builder and traversal, or a usage error naming the unknown one. */
const BuilderInfo& builder_named(std::string_view name);
const Traversal& traversal_named(std::string_view name, std::string_view slab = kDefaultSlab);
const BvhBuilderInfo& bvh_builder_named(std::string_view name);
const PkdBuilderInfo& pkd_builder_named(std::string_view name);

/* The traversals of one tree kind, each once, in registry order: what an experiment takes when
   its file lists none. */
std::vector<std::string> registered_traversals(TreeKind kind);
/* The named traversals of one kind that this CPU runs, each once; a usage error for a name that
   is unknown or of another tree kind. */
std::vector<const Traversal*> supported_traversals(const std::vector<std::string>& names,
                                                   TreeKind kind);

}  // namespace bvhlab::bench
