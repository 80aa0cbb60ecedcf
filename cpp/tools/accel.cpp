#include "accel.h"

#include "clock.h"

#include <iostream>
#include <stdexcept>
#include <string>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/bvh/traverse.h"
#include "bvhlab/bvh/wide/wide_bvh.h"
#include "bvhlab/io/json.h"
#include "bvhlab/pkd/build.h"
#include "bvhlab/trace/traversals.h"
#include "bvhlab/util/parallel.h"
#if BVHLAB_WITH_EMBREE
#include "embree/embree_spheres.h"
#endif

namespace bvhlab::cli {

namespace {

/* The homework's complete tree: slots from the scene's definition, the build, and the spheres
   made again in leaf order; the scene is never held in scene order. */
class CompleteTreeAccel final : public Accel {
 public:
  explicit CompleteTreeAccel(const RenderRequest& r)
      : tree_{Buffer<Node>(r.spheres)}, leaf_spheres_(r.spheres) {
    const SceneParams params = r.scene->params(r.spheres, r.seed);
    std::span<Node> slots = tree_.nodes;
    parallel_for(r.spheres, r.threads, [&](std::size_t i) {
      slots[i] = {bounds(r.scene->sphere(params, i)), uint32_t(i)};
    });
    r.builder->build(slots, r.config);
    parallel_for(r.spheres, r.threads, [&](std::size_t i) {
      leaf_spheres_[i] = r.scene->sphere(params, slots[i].prim());
    });
  }
  LeafSpheres leaf_spheres() const override { return leaf_spheres_; }
  std::size_t bytes() const override { return tree_.bytes(); }
  uint64_t nodes() const override { return 2 * uint64_t(tree_.leaf_count()) - 1; }
  int depth() const override { return tree_depth(tree_.leaf_count()); }
  const CompleteTree* complete_tree() const override { return &tree_; }

 private:
  TreeView tree() const override { return SceneView{tree_.nodes, leaf_spheres_}; }
  CompleteTree tree_;
  Buffer<Sphere> leaf_spheres_;
};

/* An explicit BVH, traversed as a binary tree (a ray or a 16-ray packet at a time) or, for the
   traversals of the 8-wide tree, collapsed to 8-wide nodes. */
class BvhAccel final : public Accel {
 public:
  BvhAccel(const RenderRequest& r, bool wide) {
    const SceneParams params = r.scene->params(r.spheres, r.seed);
    std::vector<Aabb> boxes(r.spheres);
    parallel_for(r.spheres, r.threads,
                 [&](std::size_t i) { boxes[i] = bounds(r.scene->sphere(params, i)); });
    bvh_ = r.bvh_builder->build(boxes, r.bvh_config);
    std::vector<Aabb>().swap(boxes);
    if (wide) {
      wide_ = collapse_to_wide(bvh_);
      bvh_ = {};
    }
    const std::span<const uint32_t> prims = wide ? wide_.prim_ids : bvh_.prim_ids;
    leaf_spheres_.resize(prims.size());
    parallel_for(prims.size(), r.threads,
                 [&](std::size_t i) { leaf_spheres_[i] = r.scene->sphere(params, prims[i]); });
  }
  LeafSpheres leaf_spheres() const override { return leaf_spheres_; }
  std::size_t bytes() const override { return wide() ? wide_.bytes() : bvh_.bytes(); }
  uint64_t nodes() const override { return wide() ? wide_.nodes.size() : bvh_.nodes.size(); }
  int depth() const override { return -1; }

 private:
  bool wide() const { return !wide_.nodes.empty(); }
  TreeView tree() const override {
    if (wide()) return WideView{wide_.nodes, wide_.prim_ids, leaf_spheres_};
    return BvhView{bvh_.nodes, bvh_.prim_ids, leaf_spheres_};
  }
  Bvh bvh_;
  WideBvh wide_;
  std::vector<Sphere> leaf_spheres_;
};

/* The P-k-d tree, its nodes made straight from the scene's definition: the spheres are never
   held apart from them. */
class PkdAccel final : public Accel {
 public:
  explicit PkdAccel(const RenderRequest& r) {
    const SceneParams params = r.scene->params(r.spheres, r.seed);
    const PkdBuildConfig config{r.pkd_builder->split, r.config.cutoff, r.threads};
    PkdProgress progress;
    if (r.spheres >= kProgressSpheres)
      progress = [](std::string_view stage, int percent) {
        std::cerr << ("bvhlab-render: P-k-d tree: " + std::string(stage) + " " +
                      std::to_string(percent) + "%\n")
                  << std::flush;
      };
    tree_ = make_pkd_tree(
        r.spheres, [&](uint64_t i) { return r.scene->sphere(params, i); }, config, progress);
  }
  LeafSpheres leaf_spheres() const override { return LeafSpheres(tree_.view()); }
  std::size_t bytes() const override { return tree_.bytes(); }
  uint64_t nodes() const override { return tree_.nodes.size(); }
  int depth() const override { return pkd_depth(tree_.nodes.size() - 1); }

 private:
  TreeView tree() const override { return tree_.view(); }
  PkdTree tree_;
};

#if BVHLAB_WITH_EMBREE
/* Intel Embree over the same spheres, one device thread for its build. Its hits name the sphere,
   so the spheres stay in scene order and Hit.leaf is set to the sphere's index. */
class EmbreeAccel final : public Accel {
 public:
  explicit EmbreeAccel(const RenderRequest& r)
      : spheres_(make_scene(*r.scene, r.spheres, r.seed).spheres),
        embree_(spheres_, embree::Config{embree::Quality::medium, 1, false}) {}
  LeafSpheres leaf_spheres() const override { return spheres_; }
  std::size_t bytes() const override { return 0; }
  uint64_t nodes() const override { return 0; }
  int depth() const override { return -1; }

 private:
  TreeView tree() const override { return &embree_; }
  void fix_leaves(std::span<Hit> hits) const override {
    for (Hit& h : hits) h.leaf = h.prim;
  }
  Buffer<Sphere> spheres_;
  embree::EmbreeSpheres embree_;
};
#endif

}  // namespace

Frame Accel::trace(const Camera& camera, int threads) const {
  Frame frame = trace_frame(tree(), camera, *traversal_, threads);
  fix_leaves(frame.hits);
  return frame;
}

bool Accel::trace_counted(const Camera& camera, int threads, Frame& frame, FrameCost& cost) const {
  if (!traversal_->counts()) return false;
  frame = trace_frame_counted(tree(), camera, *traversal_, cost, threads);
  fix_leaves(frame.hits);
  return true;
}

void Accel::trace_rays(const Traversal& traversal, std::span<const Ray> rays, Query query,
                       std::span<Hit> hits, int threads) const {
  traversal.trace(tree(), rays, query, hits, threads);
  fix_leaves(hits);
}

void Accel::trace_rays_counted(const Traversal& traversal, std::span<const Ray> rays, Query query,
                               std::span<Hit> hits, std::span<TraversalStats> stats,
                               int threads) const {
  traversal.trace_counted(tree(), rays, query, hits, stats, threads);
  fix_leaves(hits);
}

std::string traversal_registry_json() {
  const auto boolean = [](bool b) { return std::string(b ? "true" : "false"); };
  std::string out;
  for (const std::string_view name : all_traversal_names()) {
    const Traversal& t = *find_traversal(name);
    out += std::string(out.empty() ? "" : ", ") + "{\"name\": " + JsonObject::quoted(t.name) +
           ", \"tree\": " + JsonObject::quoted(tree_kind_name(t.tree)) +
           ", \"alias\": " + JsonObject::quoted(t.alias) +
           ", \"rays_per_packet\": " + std::to_string(t.rays_per_packet) +
           ", \"takes_slab\": " + boolean(t.takes_slab) +
           ", \"any_exits_early\": " + boolean(t.any_exits_early) +
           ", \"supported\": " + boolean(t.supported()) + "}";
  }
  return "[" + out + "]";
}

std::unique_ptr<Accel> build_accel(const RenderRequest& r) {
  const Traversal* traversal = find_traversal(r.traversal, r.slab);
  const TreeKind kind = r.embree                   ? TreeKind::embree
                        : r.pkd_builder != nullptr ? TreeKind::pkd
                        : r.bvh_builder == nullptr ? TreeKind::homework
                        : traversal != nullptr && traversal->tree == TreeKind::wide_bvh
                            ? TreeKind::wide_bvh
                            : TreeKind::bvh;
  if (traversal == nullptr || traversal->tree != kind)
    throw std::invalid_argument("traversal '" + r.traversal + "' is not one of the " +
                                std::string(tree_kind_name(kind)) + " tree's");
  const auto start = Clock::now();
  std::unique_ptr<Accel> accel;
  if (kind == TreeKind::embree) {
#if BVHLAB_WITH_EMBREE
    accel = std::make_unique<EmbreeAccel>(r);
#else
    throw std::invalid_argument("this bvhlab-render was built without Embree");
#endif
  } else if (kind == TreeKind::pkd) {
    accel = std::make_unique<PkdAccel>(r);
  } else if (kind == TreeKind::homework) {
    accel = std::make_unique<CompleteTreeAccel>(r);
  } else {
    accel = std::make_unique<BvhAccel>(r, kind == TreeKind::wide_bvh);
  }
  accel->build_seconds = seconds_since(start);
  accel->traversal_ = traversal;
  accel->traversal = r.traversal;
  accel->slab = traversal->slab;
  return accel;
}

}  // namespace bvhlab::cli
