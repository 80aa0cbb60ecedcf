// Issue 5, items 1 to 3: today's trees beside the homework's. The homework tree (its recursive and
// split-axis ordered traversals) against binned SAH (Wald 2007), full sweep SAH and LBVH (Karras
// 2012), each traversed as a binary tree (a ray or a 4x4 packet of rays at a time) and collapsed
// into 8-wide nodes (AVX-512, AVX2, scalar): warm build and collapse times, trace time of the
// image, and each tree's SAH cost, EPO (Aila et al. 2013), shape and tests per ray as counters.
// Every variant's image is checked first.

#include <memory>

#include "bench/harness.h"
#include "bench/timed.h"
#include "bvhlab/bvh/bvh.h"
#include "bvhlab/bvh/packet/traverse.h"
#include "bvhlab/bvh/quality.h"
#include "bvhlab/bvh/traverse.h"
#include "bvhlab/bvh/wide/traverse.h"
#include "bvhlab/trace/trace_rays.h"

namespace bvhlab::bench {
namespace {

/* One builder's trees over scene_of(n), built once for the trace benchmarks. */
struct Variant {
  PreparedBvh binary;
  WideBvh wide;
  BvhQuality quality;

  WideView wide_view() const { return {wide.nodes, wide.prim_ids, binary.leaf_spheres}; }
};

/* A traversal of any kind as two functions of a camera: its frame, timed, and its frame with
   each ray's cost, counted. */
template <class Trace, class Counted>
struct FrameFns {
  std::string name;
  Trace trace;
  Counted counted;
};
template <class Trace, class Counted>
FrameFns(std::string, Trace, Counted) -> FrameFns<Trace, Counted>;

/* A single-ray traversal, given as lambdas that call it through its function pointer (as
   trace_frame calls a registered one), traced a pixel at a time. */
template <class Trace, class Counted>
auto per_ray(std::string name, Trace trace, Counted counted) {
  return FrameFns{std::move(name), [trace](const Camera& c) { return trace_frame_with(c, trace); },
                  [counted](const Camera& c, FrameCost& cost) {
                    return trace_frame_counted_with(c, cost, counted);
                  }};
}

/* A packet traversal, traced a 4x4 tile at a time. */
auto in_packets(const PacketTraversal& t, const BvhView& view) {
  return FrameFns{std::string(t.name),
                  [&t, view](const Camera& c) { return trace_frame_packets(view, c, t); },
                  [&t, view](const Camera& c, FrameCost& cost) {
                    return trace_frame_packets_counted(view, c, t, cost);
                  }};
}

using Counters = std::vector<std::pair<std::string, double>>;

Counters quality_counters(const BvhQuality& q, double nodes, double bytes_per_sphere) {
  return {{"sah_cost", q.sah_cost},
          {"epo", q.epo},
          {"epo_stderr", q.epo_stderr},
          {"nodes", nodes},
          {"leaves", double(q.leaves)},
          {"depth", double(q.depth)},
          {"bytes_per_sphere", bytes_per_sphere}};
}

template <class Fns>
Counters cost_counters(const Camera& camera, const Fns& fns) {
  FrameCost cost;
  fns.counted(camera, cost);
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
template <class Fns>
Counters add_trace(uint64_t n, const std::string& builder, std::shared_ptr<const void> keep,
                   const Fns& fns, const Counters& quality, Counters cost = {}) {
  const Camera camera;
  require_reference_image(builder + " " + fns.name, n, fns.trace(camera));
  if (cost.empty()) cost = cost_counters(camera, fns);
  add_benchmark(bench_name("BM_Trace", {{"builder", builder},
                                        {"traversal", fns.name},
                                        {"slab", "williams"},
                                        {"n", std::to_string(n)}}),
                [keep, fns, quality, cost](benchmark::State& state) {
                  time_frames(state, Camera{}, fns.trace);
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
  const Counters quality = quality_counters(q, double(2 * n - 1), double(p->tree.bytes()) / n);
  add_benchmark(
      bench_name("BM_Build", {{"builder", "homework"}, {"leaf", "1"}, {"n", std::to_string(n)}}),
      [n, quality](benchmark::State& state) {
        time_build(state, n, builder_named("homework"), BuildConfig{}, BuildMode::warm);
        set_all(state, quality);
      })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  for (const char* name : {"recursive", "ordered_axis"}) {
    const Traversal& t = traversal_named(name);
    const SceneView view = p->view();
    add_trace(n, "homework", p,
              per_ray(
                  name, [fn = t.trace, view](const Ray& r) { return fn(view, r); },
                  [fn = t.trace_counted, view](const Ray& r, TraversalStats& s) {
                    return fn(view, r, s);
                  }),
              quality);
  }
}

void add_builder(uint64_t n, const BvhBuilderInfo& builder, const BvhConfig& config,
                 const std::vector<const WideTraversal*>& wides,
                 const std::vector<const PacketTraversal*>& packets) {
  const std::string name(builder.name), leaf = std::to_string(config.max_leaf_size);
  progress("N = " + std::to_string(n) + ": " + name + " trees, images and quality");
  auto v = std::make_shared<Variant>();
  v->binary = prepare_bvh(n, builder, config);
  v->wide = collapse_to_wide(v->binary.bvh);
  v->quality = bvh_quality(v->binary.bvh, scene_of(n).spheres);
  const Counters binary = quality_counters(v->quality, double(v->binary.bvh.nodes.size()),
                                           double(v->binary.bvh.bytes()) / double(n));
  const Counters wide = quality_counters(v->quality, double(v->wide.nodes.size()),
                                         double(v->wide.bytes()) / double(n));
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
  add_trace(n, name, v,
            per_ray(
                "binary", [fn = &trace_bvh_fast, view](const Ray& r) { return fn(view, r); },
                [view](const Ray& r, TraversalStats& s) { return trace_bvh_counted(view, r, s); }),
            binary);
  for (const PacketTraversal* t : packets) add_trace(n, name, v, in_packets(*t, view), binary);
  const WideView wview = v->wide_view();
  Counters wide_cost;
  for (const WideTraversal* t : wides) {
    wide_cost = add_trace(
        n, name, v,
        per_ray(
            std::string(t->name), [fn = t->trace, wview](const Ray& r) { return fn(wview, r); },
            [fn = t->trace_counted, wview](const Ray& r, TraversalStats& s) {
              return fn(wview, r, s);
            }),
        wide, wide_cost);
  }
}

void register_all(ExperimentArgs& args) {
  const auto sizes = args.integers("spheres", {10000, 1000000}, 1, Node::kMaxPrims - 1);
  const auto names = args.words("builders", {"sah_binned", "sah_sweep", "lbvh"});
  const auto leaves = args.integers("leaf", {4}, 1, BvhConfig::kMaxLeafSize);
  const auto bins = args.integers("bins", {16}, BvhConfig::kMinBins, BvhConfig::kMaxBins);
  const auto wide_names = args.words("wide", {"wide8_avx512", "wide8_avx2", "wide8_scalar"});
  const auto packet_names = args.words("packets", {"packet16_avx512", "packet16_scalar"});
  args.reject_unused();
  std::vector<const WideTraversal*> wides;  // those this CPU lacks are left out
  for (const std::string& name : wide_names) {
    const WideTraversal* t = find_wide_traversal(name);
    if (t == nullptr) usage_error("unknown wide traversal '" + name + "'");
    if (t->supported()) wides.push_back(t);
  }
  std::vector<const PacketTraversal*> packets;
  for (const std::string& name : packet_names) {
    const PacketTraversal* t = find_packet_traversal(name);
    if (t == nullptr) usage_error("unknown packet traversal '" + name + "'");
    if (t->supported()) packets.push_back(t);
  }
  std::vector<const BvhBuilderInfo*> builders;
  for (const std::string& name : names) {
    builders.push_back(find_bvh_builder(name));
    if (builders.back() == nullptr) usage_error("unknown builder '" + name + "'");
  }
  for (const uint64_t n : sizes) {
    add_homework(n);
    for (const BvhBuilderInfo* b : builders)
      for (const uint64_t leaf : leaves)
        add_builder(n, *b, {uint32_t(leaf), uint32_t(bins[0])}, wides, packets);
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "modern_trees", bvhlab::bench::register_all);
}
