// Every core: the homework build and its traces, and the binned-SAH tree's trace by 4x4 ray
// packets (bvhlab's fastest), on 1 and 2 threads, side by side; and the same traversals on the
// image's diffuse secondary rays (trace/diffuse.h), where a renderer spends its time. Each thread
// count must build the byte-identical tree, trace the identical image and give the reference's
// nearest hit to every diffuse ray before it is timed. Beside them the builds of the
// best-quality BVH (sweep SAH: a node's two subtrees at once) and of the P-k-d tree, each the
// same tree for any thread count, checked node for node.

#include <cstring>

#include "bench/diffuse_workload.h"
#include "bench/harness.h"
#include "bench/timed.h"

namespace bvhlab::bench {
namespace {

/* An explicit BVH's build (time_bvh_build) on `threads` threads, once it gives `one`, the
   one-thread tree. */
void add_bvh_build(uint64_t n, const BvhBuilderInfo& builder, const Bvh& one, int threads) {
  const std::string name(builder.name);
  const BvhConfig config{BvhConfig{}.max_leaf_size, BvhConfig{}.bins, threads};
  const Bvh many = prepare_bvh(n, builder, config).bvh;
  if (one.nodes.size() != many.nodes.size() || one.prim_ids != many.prim_ids ||
      std::memcmp(one.nodes.data(), many.nodes.data(), one.nodes.size() * sizeof(BvhNode)) != 0)
    usage_error(name + " on " + std::to_string(threads) +
                " threads builds another tree at N=" + std::to_string(n));
  add_benchmark(
      bench_name("BM_Build", {{"builder", name},
                              {"leaf", std::to_string(config.max_leaf_size)},
                              {"threads", std::to_string(threads)},
                              {"n", std::to_string(n)}}),
      [n, &builder, config](benchmark::State& state) { time_bvh_build(state, n, builder, config); })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

/* The P-k-d tree's build (time_pkd_build) on `threads` threads, once it gives `one`, the
   one-thread tree (its nodes: the uniform scene has no radii of its own). */
void add_pkd_build(uint64_t n, const PkdBuilderInfo& builder, const PkdTree& one, int threads) {
  const std::string name(builder.name);
  const PkdTree many = prepare_pkd(n, builder, "uniform", threads);
  if (std::memcmp(one.nodes.data(), many.nodes.data(), n * sizeof(PkdNode)) != 0)
    usage_error(name + " on " + std::to_string(threads) +
                " threads builds another tree at N=" + std::to_string(n));
  add_benchmark(bench_name("BM_Build", {{"builder", name},
                                        {"threads", std::to_string(threads)},
                                        {"n", std::to_string(n)}}),
                [n, &builder, threads](benchmark::State& state) {
                  time_pkd_build(state, n, builder, "uniform", threads);
                })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

void register_all(ExperimentArgs& args) {
  const auto sizes = args.integers("spheres", {1000000, 10000000}, 1, Node::kMaxPrims - 1);
  const auto counts = args.integers("threads", {1, 2}, 1, 256);
  const auto names = args.words("traversals", registered_traversals(TreeKind::homework));
  const uint64_t spp = args.integer("spp", 4, 1, 1024);
  const auto bvh_names = args.words("bvh_builders", {"sah_sweep"});
  const auto pkd_names = args.words("pkd_builders", {"pkd"});
  args.reject_unused();
  std::vector<const BvhBuilderInfo*> bvh_builders;
  for (const std::string& name : bvh_names) bvh_builders.push_back(&bvh_builder_named(name));
  std::vector<const PkdBuilderInfo*> pkd_builders;
  for (const std::string& name : pkd_names) pkd_builders.push_back(&pkd_builder_named(name));
  supported_traversals(names, TreeKind::homework);  // known names of the homework tree only
  const BuilderInfo& builder = builder_named("homework");
  const Traversal& packets = fastest_traversal(TreeKind::bvh);
  for (const uint64_t n : sizes) {
    progress("N = " + std::to_string(n) + ": the tree and image for every thread count");
    auto one = std::make_shared<Prepared>(prepare(n, "homework"));
    auto sah = std::make_shared<PreparedBvh>(prepare_bvh(n, bvh_builder_named("sah_binned")));
    auto diffuse =
        std::make_shared<const DiffuseWorkload>(diffuse_workload(*one, n, "uniform", spp));
    // keep: the tree's owner, for as long as its benchmark may run.
    const auto add_secondary = [&](const std::string& builder, const TreeView& tree,
                                   const std::shared_ptr<const void>& keep,
                                   const Traversal& traversal, uint64_t t) {
      const std::string line = builder + "/" + std::string(traversal.name);
      require_nearest_hits(line + " on " + std::to_string(t) + " threads", *diffuse, tree,
                           traversal, int(t));
      add_benchmark(bench_name("BM_Secondary", {{"builder", builder},
                                                {"traversal", std::string(traversal.name)},
                                                {"slab", "williams"},
                                                {"spp", std::to_string(spp)},
                                                {"threads", std::to_string(t)},
                                                {"n", std::to_string(n)}}),
                    [diffuse, keep, tree, &traversal, t](benchmark::State& state) {
                      time_rays(state, tree, traversal, diffuse->rays, Query::closest, int(t));
                    })
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    };
    std::vector<Bvh> bvh_one;  // each builder's one-thread tree, which every count must give
    for (const BvhBuilderInfo* b : bvh_builders) bvh_one.push_back(prepare_bvh(n, *b).bvh);
    std::vector<PkdTree> pkd_one;
    for (const PkdBuilderInfo* b : pkd_builders) pkd_one.push_back(prepare_pkd(n, *b));
    for (const uint64_t t : counts) {
      const int threads = int(t);
      const Prepared p = prepare(n, "homework", {kDefaultCutoff, threads});
      if (std::memcmp(p.tree.nodes.data(), one->tree.nodes.data(), one->tree.bytes()) != 0)
        usage_error(std::to_string(threads) +
                    " threads build another tree at N=" + std::to_string(n));
      add_benchmark(bench_name("BM_Build", {{"builder", "homework"},
                                            {"cutoff", "8"},
                                            {"mode", "warm"},
                                            {"threads", std::to_string(t)},
                                            {"n", std::to_string(n)}}),
                    [n, &builder, threads](benchmark::State& state) {
                      time_build(state, n, builder, {kDefaultCutoff, threads}, BuildMode::warm);
                    })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
      for (const std::string& name : names) {
        const Traversal& traversal = traversal_named(name);
        require_reference_image(name + " on " + std::to_string(threads) + " threads", n,
                                trace_frame(one->view(), Camera{}, traversal, threads));
        add_benchmark(bench_name("BM_Trace", {{"builder", "homework"},
                                              {"traversal", name},
                                              {"slab", "williams"},
                                              {"threads", std::to_string(t)},
                                              {"n", std::to_string(n)}}),
                      [one, &traversal, threads](benchmark::State& state) {
                        time_trace(state, one->view(), traversal, threads);
                      })
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
        add_secondary("homework", one->view(), one, traversal, t);
      }
      const std::string packet_name(packets.name);
      require_reference_image(
          "sah_binned/" + packet_name + " on " + std::to_string(threads) + " threads", n,
          trace_frame(sah->view(), Camera{}, packets, threads));
      add_benchmark(bench_name("BM_Trace", {{"builder", "sah_binned"},
                                            {"traversal", packet_name},
                                            {"slab", "williams"},
                                            {"threads", std::to_string(t)},
                                            {"n", std::to_string(n)}}),
                    [sah, &packets, threads](benchmark::State& state) {
                      time_trace(state, sah->view(), packets, threads);
                    })
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
      add_secondary("sah_binned", sah->view(), sah, packets, t);
      for (std::size_t k = 0; k < bvh_builders.size(); ++k)
        add_bvh_build(n, *bvh_builders[k], bvh_one[k], threads);
      for (std::size_t k = 0; k < pkd_builders.size(); ++k)
        add_pkd_build(n, *pkd_builders[k], pkd_one[k], threads);
    }
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "threads", bvhlab::bench::register_all);
}
