// Today's trees beside the homework's. The homework tree (its recursive and
// split-axis ordered traversals) against binned SAH (Wald 2007), full sweep SAH and LBVH (Karras
// 2012), each traversed as a binary tree (a ray or a 4x4 packet of rays at a time) and collapsed
// into 8-wide nodes (AVX-512, AVX2, scalar): warm build and collapse times, trace time of the
// image, and each tree's SAH cost, EPO (Aila et al. 2013), shape and tests per ray as counters.
// The homework's own tree is also among the explicit BVHs (homework_bvh), traced by the same
// traversals, so that a tree and a traversal are compared apart; and its boxless descendant, the
// balanced P-k-d tree (Wald et al. 2015), whose nodes are the spheres. Each trace names its
// packet width and its whole structure's bytes a sphere (nodes, ids and the spheres the
// traversal reads), so that the P-k-d tree's single ray is set against the BVHs' on both. Every
// variant's image is checked first.

#include <memory>

#include "bench/harness.h"
#include "bench/timed.h"
#include "bvhlab/bvh/bvh.h"
#include "bvhlab/bvh/quality.h"
#include "bvhlab/bvh/traverse.h"
#include "bvhlab/bvh/wide/traverse.h"
#include "bvhlab/trace/traversals.h"

namespace bvhlab::bench {
namespace {

/* One builder's trees over scene_of(n), built once for the trace benchmarks. */
struct Variant {
  PreparedBvh binary;
  WideBvh wide;
  BvhQuality quality;

  WideView wide_view() const { return {wide.nodes, wide.prim_ids, binary.leaf_spheres}; }
};

using Counters = std::vector<std::pair<std::string, double>>;

/* bytes: the tree's nodes and ids; the structure adds the spheres its traversals read. */
Counters quality_counters(const BvhQuality& q, double nodes, double bytes, uint64_t n) {
  return {{"sah_cost", q.sah_cost},
          {"epo", q.epo},
          {"epo_stderr", q.epo_stderr},
          {"nodes", nodes},
          {"leaves", double(q.leaves)},
          {"depth", double(q.depth)},
          {"bytes_per_sphere", bytes / double(n)},
          {"structure_bytes_per_sphere", (bytes + double(n * sizeof(Sphere))) / double(n)}};
}

Counters cost_counters(const Camera& camera, const TreeView& tree, const Traversal& t) {
  FrameCost cost;
  trace_frame_counted(tree, camera, t, cost);
  const double rays = double(camera.width) * camera.height;
  return {{"box_tests_per_ray", double(cost.total.box_tests) / rays},
          {"nodes_visited_per_ray", double(cost.total.nodes_visited) / rays},
          {"sphere_tests_per_ray", double(cost.total.sphere_tests) / rays}};
}

void set_all(benchmark::State& state, const Counters& a, const Counters& b = {}) {
  for (const auto& [k, v] : a) state.counters[k] = v;
  for (const auto& [k, v] : b) state.counters[k] = v;
}

/* Verifies the image and registers the timed trace; the cost per ray is measured unless given
   (the wide node tests all visit the same nodes in the same order). Returns the cost. */
Counters add_trace(uint64_t n, const std::string& builder, std::shared_ptr<const void> keep,
                   const TreeView& tree, const Traversal& t, Counters quality, Counters cost = {}) {
  const Camera camera;
  const std::string name(t.name);
  require_reference_image(builder + " " + name, n, trace_frame(tree, camera, t));
  if (cost.empty()) cost = cost_counters(camera, tree, t);
  quality.emplace_back("rays_per_packet", double(t.rays_per_packet));
  add_benchmark(bench_name("BM_Trace", {{"builder", builder},
                                        {"traversal", name},
                                        {"slab", std::string(t.slab)},
                                        {"n", std::to_string(n)}}),
                [keep, tree, &t, quality, cost](benchmark::State& state) {
                  time_trace(state, tree, t);
                  set_all(state, quality, cost);
                })
      ->Unit(benchmark::kMillisecond);
  return cost;
}

void add_homework(uint64_t n) {
  progress("N = " + std::to_string(n) + ": homework tree, images and quality");
  auto p = std::make_shared<Prepared>(prepare(n, "homework"));
  const BvhQuality q =
      bvh_quality(bvh_of_complete_tree(p->tree.nodes, p->leaf_spheres), scene_of(n).spheres);
  const Counters quality = quality_counters(q, double(2 * n - 1), double(p->tree.bytes()), n);
  add_benchmark(
      bench_name("BM_Build", {{"builder", "homework"}, {"leaf", "1"}, {"n", std::to_string(n)}}),
      [n, quality](benchmark::State& state) {
        time_build(state, n, builder_named("homework"), BuildConfig{}, BuildMode::warm);
        set_all(state, quality);
      })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  for (const char* name : {"recursive", "ordered_axis"})
    add_trace(n, "homework", p, p->view(), traversal_named(name), quality);
}

void add_builder(uint64_t n, const BvhBuilderInfo& builder, const BvhConfig& config,
                 const std::vector<const Traversal*>& wides,
                 const std::vector<const Traversal*>& packets) {
  const std::string name(builder.name), leaf = std::to_string(config.max_leaf_size);
  progress("N = " + std::to_string(n) + ": " + name + " trees, images and quality");
  auto v = std::make_shared<Variant>();
  v->binary = prepare_bvh(n, builder, config);
  v->wide = collapse_to_wide(v->binary.bvh);
  v->quality = bvh_quality(v->binary.bvh, scene_of(n).spheres);
  const Counters binary = quality_counters(v->quality, double(v->binary.bvh.nodes.size()),
                                           double(v->binary.bvh.bytes()), n);
  const Counters wide =
      quality_counters(v->quality, double(v->wide.nodes.size()), double(v->wide.bytes()), n);
  add_benchmark(
      bench_name("BM_Build", {{"builder", name}, {"leaf", leaf}, {"n", std::to_string(n)}}),
      [n, &builder, config, binary](benchmark::State& state) {
        time_bvh_build(state, n, builder, config);
        set_all(state, binary);
      })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  add_benchmark(
      bench_name("BM_Collapse",
                 {{"builder", name}, {"leaf", leaf}, {"width", "8"}, {"n", std::to_string(n)}}),
      [v, wide](benchmark::State& state) {
        for (auto _ : state) {
          WideBvh w = collapse_to_wide(v->binary.bvh);
          benchmark::DoNotOptimize(w.nodes.data());
        }
        set_all(state, wide);
      })
      ->Unit(benchmark::kMillisecond);
  const BvhView view = v->binary.view();
  add_trace(n, name, v, view, traversal_named("binary"), binary);
  for (const Traversal* t : packets) add_trace(n, name, v, view, *t, binary);
  const WideView wview = v->wide_view();
  Counters wide_cost;
  for (const Traversal* t : wides) wide_cost = add_trace(n, name, v, wview, *t, wide, wide_cost);
}

/* The P-k-d tree: no boxes, so no SAH cost or EPO; its nodes are its whole structure. */
void add_pkd(uint64_t n, const PkdBuilderInfo& builder,
             const std::vector<const Traversal*>& traversals) {
  const std::string name(builder.name);
  progress("N = " + std::to_string(n) + ": " + name + " tree and images");
  auto tree = std::make_shared<PkdTree>(prepare_pkd(n, builder));
  const double bytes = double(tree->bytes()) / double(n);
  const Counters shape = {{"nodes", double(n)},
                          {"depth", double(pkd_depth(n - 1))},
                          {"bytes_per_sphere", bytes},
                          {"structure_bytes_per_sphere", bytes}};
  add_benchmark(
      bench_name("BM_Build", {{"builder", name}, {"leaf", "1"}, {"n", std::to_string(n)}}),
      [n, &builder, shape](benchmark::State& state) {
        time_pkd_build(state, n, builder);
        set_all(state, shape);
      })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  for (const Traversal* t : traversals) add_trace(n, name, tree, tree->view(), *t, shape);
}

void register_all(ExperimentArgs& args) {
  const auto sizes = args.integers("spheres", {10000, 1000000}, 1, Node::kMaxPrims - 1);
  std::vector<std::string> every_builder;
  for (const BvhBuilderInfo& b : bvh_builders()) every_builder.emplace_back(b.name);
  const auto names = args.words("builders", every_builder);
  const auto leaves = args.integers("leaf", {4}, 1, BvhConfig::kMaxLeafSize);
  const auto bins = args.integers("bins", {16}, BvhConfig::kMinBins, BvhConfig::kMaxBins);
  const auto wide_names = args.words("wide", registered_traversals(TreeKind::wide_bvh));
  // The binary tree's packet traversals, beside its single-ray one, which is always measured.
  std::vector<std::string> every_packet;
  for (const std::string_view name : packet_traversal_names(TreeKind::bvh))
    every_packet.emplace_back(name);
  const auto packet_names = args.words("packets", every_packet);
  std::vector<std::string> every_pkd;
  for (const PkdBuilderInfo& b : pkd_builders()) every_pkd.emplace_back(b.name);
  const auto pkd_names = args.words("pkd_builders", every_pkd);
  const auto pkd_traversal_names =
      args.words("pkd_traversals", registered_traversals(TreeKind::pkd));
  args.reject_unused();
  // Those this CPU lacks are left out.
  const std::vector<const Traversal*> wides = supported_traversals(wide_names, TreeKind::wide_bvh);
  const std::vector<const Traversal*> packets = supported_traversals(packet_names, TreeKind::bvh);
  for (const std::string& name : packet_names)
    if (!traversal_named(name).traces_packets())
      usage_error("--packets: '" + name + "' traces a ray at a time, not packets");
  const std::vector<const Traversal*> pkd_traversals =
      supported_traversals(pkd_traversal_names, TreeKind::pkd);
  std::vector<const BvhBuilderInfo*> builders;
  for (const std::string& name : names) builders.push_back(&bvh_builder_named(name));
  std::vector<const PkdBuilderInfo*> pkds;
  for (const std::string& name : pkd_names) pkds.push_back(&pkd_builder_named(name));
  for (const uint64_t n : sizes) {
    add_homework(n);
    for (const BvhBuilderInfo* b : builders) {
      // A builder that fixes its leaves (homework_bvh: one sphere a leaf) is built once, and
      // its results name its own leaf size.
      const std::vector<uint64_t> own = {b->fixed_leaf_size};
      for (const uint64_t leaf : b->fixed_leaf_size != 0 ? own : leaves)
        add_builder(n, *b, {uint32_t(leaf), uint32_t(bins[0])}, wides, packets);
    }
    for (const PkdBuilderInfo* b : pkds) add_pkd(n, *b, pkd_traversals);
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "modern_trees", bvhlab::bench::register_all);
}
