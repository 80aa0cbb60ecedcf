#pragma once
// What bvhlab-render traces, behind one interface: the homework's complete tree (any of its
// builders), an explicit BVH (SAH or LBVH, binary or collapsed to 8-wide), the P-k-d tree, or
// Intel Embree, each traced by the registered traversal the request names
// (bvhlab/trace/traversals.h).

#include <memory>
#include <span>
#include <string>

#include "bvhlab/homework/node.h"
#include "bvhlab/trace/leaf_spheres.h"
#include "bvhlab/trace/trace.h"
#include "render_request.h"

namespace bvhlab::cli {

class Accel {
 public:
  virtual ~Accel() = default;

  /* The image, on `threads` threads; Hit.leaf indexes leaf_spheres(). */
  Frame trace(const Camera& camera, int threads) const;
  /* The image through the counting traversal, with its cost; false where there is none. */
  bool trace_counted(const Camera& camera, int threads, Frame& frame, FrameCost& cost) const;
  /* Any rays (the secondary ones) through `traversal`, of this structure's kind, on `threads`
     threads; Hit.leaf indexes leaf_spheres(). With `stats`, through the counting
     instantiation, each ray's work there (the traversal must count). */
  void trace_rays(const Traversal& traversal, std::span<const Ray> rays, Query query,
                  std::span<Hit> hits, int threads) const;
  void trace_rays_counted(const Traversal& traversal, std::span<const Ray> rays, Query query,
                          std::span<Hit> hits, std::span<TraversalStats> stats, int threads) const;
  virtual LeafSpheres leaf_spheres() const = 0;
  virtual std::size_t bytes() const = 0;
  virtual uint64_t nodes() const = 0;
  virtual int depth() const = 0;
  /* The homework's tree, for images of the hierarchy; nullptr for the other structures. */
  virtual const CompleteTree* complete_tree() const { return nullptr; }

  std::string traversal; /* the traversal's name, as the report prints it */
  std::string slab;      /* the box test's */
  double build_seconds = 0;

 protected:
  /* The structure as its traversals read it. */
  virtual TreeView tree() const = 0;
  /* Hits as leaf_spheres() indexes them, where the traversal's do not already. */
  virtual void fix_leaves(std::span<Hit>) const {}
  const Traversal* traversal_ = nullptr;

  friend std::unique_ptr<Accel> build_accel(const RenderRequest& r);
};

/* The traversal registry as a JSON array for --list: each traversal once, in registry order,
   with its tree kind, alias, rays it traces as one packet, whether it takes a box test and exits
   any-hit early, and whether this CPU runs it. */
std::string traversal_registry_json();

/* Builds what the request names, timing everything from the scene's definition to a structure
   ready to trace (the spheres are made on the fly, on r.threads threads where it can). Throws
   std::invalid_argument if the traversal is not one of the structure's kind. */
std::unique_ptr<Accel> build_accel(const RenderRequest& r);

/* From this many spheres (a build of seconds on), the P-k-d tree's build says how far it is. */
inline constexpr uint64_t kProgressSpheres = 10'000'000;

}  // namespace bvhlab::cli
