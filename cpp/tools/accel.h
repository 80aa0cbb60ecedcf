#pragma once
// What bvhlab-render traces, behind one interface: the homework's complete tree (any of its
// builders and traversals), an explicit BVH (SAH or LBVH, binary or 8-wide), or Intel Embree.

#include <memory>
#include <span>
#include <string>

#include "bvhlab/homework/node.h"
#include "bvhlab/trace/trace.h"
#include "render_request.h"

namespace bvhlab::cli {

class Accel {
 public:
  virtual ~Accel() = default;

  /* The image, on `threads` threads; Hit.leaf indexes leaf_spheres(). */
  virtual Frame trace(const Camera& camera, int threads) const = 0;
  /* The image through a counting traversal, with its cost; false where there is none. */
  virtual bool trace_counted(const Camera& camera, int threads, Frame& frame,
                             FrameCost& cost) const = 0;
  virtual std::span<const Sphere> leaf_spheres() const = 0;
  virtual std::size_t bytes() const = 0;
  virtual uint64_t nodes() const = 0;
  virtual int depth() const = 0;
  /* The homework's tree, for images of the hierarchy; nullptr for the other structures. */
  virtual const CompleteTree* complete_tree() const { return nullptr; }

  std::string traversal; /* the traversal's name, as the report prints it */
  std::string slab;      /* the box test's */
  double build_seconds = 0;
};

/* Builds what the request names, timing everything from the scene's definition to a structure
   ready to trace (the spheres are made on the fly, on r.threads threads where it can). */
std::unique_ptr<Accel> build_accel(const RenderRequest& r);

}  // namespace bvhlab::cli
