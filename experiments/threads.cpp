// Every core: the homework build and its traces, and the binned-SAH tree's trace by 4x4 ray
// packets (bvhlab's fastest), on 1 and 2 threads, side by side. Each thread count must build the
// byte-identical tree and trace the identical image before it is timed.

#include <cstring>

#include "bench/harness.h"
#include "bench/timed.h"

namespace bvhlab::bench {
namespace {

void register_all(ExperimentArgs& args) {
  const auto sizes = args.integers("spheres", {1000000, 10000000}, 1, Node::kMaxPrims - 1);
  const auto counts = args.integers("threads", {1, 2}, 1, 256);
  const auto names = args.words("traversals", registered_traversals(TreeKind::homework));
  args.reject_unused();
  supported_traversals(names, TreeKind::homework);  // known names of the homework tree only
  const BuilderInfo& builder = builder_named("homework");
  const Traversal& packets = fastest_traversal(TreeKind::bvh);
  for (const uint64_t n : sizes) {
    progress("N = " + std::to_string(n) + ": the tree and image for every thread count");
    auto one = std::make_shared<Prepared>(prepare(n, "homework"));
    auto sah = std::make_shared<PreparedBvh>(prepare_bvh(n, bvh_builder_named("sah_binned")));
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
    }
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "threads", bvhlab::bench::register_all);
}
