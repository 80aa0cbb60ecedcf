#include "accel.h"

#include <chrono>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/bvh/packet/traverse.h"
#include "bvhlab/bvh/traverse.h"
#include "bvhlab/bvh/wide/traverse.h"
#include "bvhlab/trace/trace_rays.h"
#include "bvhlab/util/parallel.h"
#include "embree/embree_spheres.h"

namespace bvhlab::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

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
    traversal_ = find_traversal(r.traversal, r.slab);
  }
  Frame trace(const Camera& c, int threads) const override {
    return trace_frame(view(), c, *traversal_, threads);
  }
  bool trace_counted(const Camera& c, int threads, Frame& f, FrameCost& cost) const override {
    f = trace_frame_counted(view(), c, *traversal_, cost, threads);
    return true;
  }
  std::span<const Sphere> leaf_spheres() const override { return leaf_spheres_; }
  std::size_t bytes() const override { return tree_.bytes(); }
  uint64_t nodes() const override { return 2 * uint64_t(tree_.leaf_count()) - 1; }
  int depth() const override { return tree_depth(tree_.leaf_count()); }
  const CompleteTree* complete_tree() const override { return &tree_; }

 private:
  SceneView view() const { return {tree_.nodes, leaf_spheres_}; }
  CompleteTree tree_;
  Buffer<Sphere> leaf_spheres_;
  const Traversal* traversal_;
};

/* An explicit BVH, traversed as a binary tree (a ray or a 4x4 packet at a time) or collapsed to
   8-wide nodes. */
class BvhAccel final : public Accel {
 public:
  explicit BvhAccel(const RenderRequest& r) {
    const SceneParams params = r.scene->params(r.spheres, r.seed);
    std::vector<Aabb> boxes(r.spheres);
    parallel_for(r.spheres, r.threads,
                 [&](std::size_t i) { boxes[i] = bounds(r.scene->sphere(params, i)); });
    bvh_ = r.bvh_builder->build(boxes, r.bvh_config);
    std::vector<Aabb>().swap(boxes);
    packet_traversal_ = r.traversal == "packet16" ? &fastest_packet_traversal()
                                                  : find_packet_traversal(r.traversal);
    if (r.traversal != "binary" && packet_traversal_ == nullptr) {
      wide_ = collapse_to_wide(bvh_);
      wide_traversal_ =
          r.traversal == "wide8" ? &fastest_wide_traversal() : find_wide_traversal(r.traversal);
      bvh_ = {};
    }
    const std::span<const uint32_t> prims = wide_traversal_ ? wide_.prim_ids : bvh_.prim_ids;
    leaf_spheres_.resize(prims.size());
    parallel_for(prims.size(), r.threads,
                 [&](std::size_t i) { leaf_spheres_[i] = r.scene->sphere(params, prims[i]); });
  }
  Frame trace(const Camera& c, int threads) const override {
    if (packet_traversal_) return trace_frame_packets(binary(), c, *packet_traversal_, threads);
    if (wide_traversal_)
      return trace_frame_with(
          c, [&](const Ray& ray) { return wide_traversal_->trace(wide(), ray); }, threads);
    return trace_frame_with(
        c, [&](const Ray& ray) { return trace_bvh_fast(binary(), ray); }, threads);
  }
  bool trace_counted(const Camera& c, int threads, Frame& f, FrameCost& cost) const override {
    if (packet_traversal_)
      f = trace_frame_packets_counted(binary(), c, *packet_traversal_, cost, threads);
    else if (wide_traversal_)
      f = trace_frame_counted_with(
          c, cost,
          [&](const Ray& ray, TraversalStats& s) {
            return wide_traversal_->trace_counted(wide(), ray, s);
          },
          threads);
    else
      f = trace_frame_counted_with(
          c, cost,
          [&](const Ray& ray, TraversalStats& s) { return trace_bvh_counted(binary(), ray, s); },
          threads);
    return true;
  }
  std::span<const Sphere> leaf_spheres() const override { return leaf_spheres_; }
  std::size_t bytes() const override { return wide_traversal_ ? wide_.bytes() : bvh_.bytes(); }
  uint64_t nodes() const override {
    return wide_traversal_ ? wide_.nodes.size() : bvh_.nodes.size();
  }
  int depth() const override { return -1; }

 private:
  BvhView binary() const { return {bvh_.nodes, bvh_.prim_ids, leaf_spheres_}; }
  WideView wide() const { return {wide_.nodes, wide_.prim_ids, leaf_spheres_}; }
  Bvh bvh_;
  WideBvh wide_;
  const WideTraversal* wide_traversal_ = nullptr;
  const PacketTraversal* packet_traversal_ = nullptr;
  std::vector<Sphere> leaf_spheres_;
};

/* Intel Embree over the same spheres, one device thread for its build. Its hits name the sphere,
   so the spheres stay in scene order and Hit.leaf is set to the sphere's index. */
class EmbreeAccel final : public Accel {
 public:
  explicit EmbreeAccel(const RenderRequest& r)
      : spheres_(make_scene(*r.scene, r.spheres, r.seed).spheres),
        embree_(spheres_, embree::Config{embree::Quality::medium, 1, false}),
        packets_(r.traversal == "rtcIntersect16") {}
  Frame trace(const Camera& c, int threads) const override {
    Frame f = packets_ ? embree_.trace_frame_packets(c)
                       : trace_frame_with(
                             c, [&](const Ray& ray) { return embree_.trace(ray); }, threads);
    for (Hit& h : f.hits) h.leaf = h.prim;
    return f;
  }
  bool trace_counted(const Camera&, int, Frame&, FrameCost&) const override { return false; }
  std::span<const Sphere> leaf_spheres() const override { return spheres_; }
  std::size_t bytes() const override { return 0; }
  uint64_t nodes() const override { return 0; }
  int depth() const override { return -1; }

 private:
  Buffer<Sphere> spheres_;
  embree::EmbreeSpheres embree_;
  bool packets_;
};

}  // namespace

std::unique_ptr<Accel> build_accel(const RenderRequest& r) {
  const auto start = Clock::now();
  std::unique_ptr<Accel> accel;
  if (r.embree) {
    accel = std::make_unique<EmbreeAccel>(r);
  } else if (r.bvh_builder != nullptr) {
    accel = std::make_unique<BvhAccel>(r);
  } else {
    accel = std::make_unique<CompleteTreeAccel>(r);
  }
  accel->build_seconds = seconds_since(start);
  accel->traversal = r.traversal;
  accel->slab = r.embree ? "embree" : r.slab;
  return accel;
}

}  // namespace bvhlab::cli
