#pragma once
// Test-only: one scene's structure of every tree kind, so that any registered traversal can be
// run over it: the homework tree, a binned-SAH BVH (binary and collapsed to 8-wide), the P-k-d
// tree and, where Embree is built, Embree's scene.

#include <memory>
#include <span>
#include <stdexcept>
#include <vector>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/bvh/traverse.h"
#include "bvhlab/bvh/wide/wide_bvh.h"
#include "bvhlab/pkd/build.h"
#include "bvhlab/testing/testing.h"
#include "bvhlab/trace/batch.h"
#if BVHLAB_WITH_EMBREE
#include "embree/embree_spheres.h"
#endif

namespace bvhlab::test {

struct EveryTree {
  TestScene homework;
  Bvh bvh;
  WideBvh wide;
  std::vector<Sphere> bvh_spheres; /* in prim_ids order, shared by the binary and wide trees */
  PkdTree pkd;
#if BVHLAB_WITH_EMBREE
  std::unique_ptr<embree::EmbreeSpheres> embree;
#endif

  explicit EveryTree(std::span<const Sphere> spheres, const BvhConfig& config = {})
      : homework(spheres),
        bvh(find_bvh_builder("sah_binned")->build(homework.boxes, config)),
        wide(collapse_to_wide(bvh)),
        bvh_spheres(bvh_leaf_spheres(bvh.prim_ids, spheres)),
        pkd(make_pkd_tree(spheres)) {
#if BVHLAB_WITH_EMBREE
    embree = std::make_unique<embree::EmbreeSpheres>(spheres);
#endif
  }

  std::span<const Sphere> spheres() const {
    return homework.spheres;
  }

  /* The tree a traversal of this kind reads (the homework builder's tree for the homework). */
  TreeView view(TreeKind kind) const {
    switch (kind) {
      case TreeKind::homework:
        return homework.view(0);
      case TreeKind::bvh:
        return BvhView{bvh.nodes, bvh.prim_ids, bvh_spheres};
      case TreeKind::wide_bvh:
        return WideView{wide.nodes, wide.prim_ids, bvh_spheres};
      case TreeKind::pkd:
        return pkd.view();
      case TreeKind::embree:
#if BVHLAB_WITH_EMBREE
        return static_cast<const embree::EmbreeSpheres*>(embree.get());
#else
        break;
#endif
    }
    throw std::logic_error("no tree of this kind");
  }
};

}  // namespace bvhlab::test
