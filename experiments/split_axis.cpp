// The homework: "instead of routinely cycling through the coordinates at each subdivision, each
// box was 'cut' along its longest dimension. It improved the ray-tracing times somewhat, but the
// increased preprocessing time made the total time slightly worse." Build and trace of both, with
// each tree's SAH cost and box shapes as counters.

#include "bench/harness.h"
#include "bench/timed.h"
#include "bvhlab/homework/quality.h"

namespace bvhlab::bench {
namespace {

void register_all(ExperimentArgs& args) {
  const auto sizes =
      args.integers("spheres", {10000, 100000, 1000000, 10000000}, 1, Node::kMaxPrims - 1);
  const auto names = args.words("builders", {"homework", "longest_axis"});
  args.reject_unused();
  const Traversal& traversal = traversal_named("recursive");
  for (const uint64_t n : sizes) {
    for (const std::string& name : names) {
      progress("N = " + std::to_string(n) + ": " + name + " tree, image and quality");
      const BuilderInfo& builder = builder_named(name);
      auto p = std::make_shared<Prepared>(prepare(n, name));
      require_reference_image(name, n, trace_frame(p->view(), Camera{}, traversal));
      const TreeCounters counters = tree_counters(*p, traversal);
      const TreeQuality q = tree_quality(p->tree.nodes, p->leaf_spheres);
      const auto set_all = [counters, q](benchmark::State& state) {
        set_counters(state, counters);
        state.counters["sah_cost"] = q.sah_cost;
        state.counters["area_weighted_aspect"] = q.area_weighted_aspect;
        state.counters["thin_fraction"] = q.thin_fraction;
      };
      add_benchmark(
          bench_name(
              "BM_Build",
              {{"builder", name}, {"cutoff", "8"}, {"mode", "cold"}, {"n", std::to_string(n)}}),
          [n, &builder, set_all](benchmark::State& state) {
            time_build(state, n, builder, BuildConfig{}, BuildMode::cold);
            set_all(state);
          })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
      add_benchmark(bench_name("BM_Trace", {{"builder", name},
                                            {"traversal", "recursive"},
                                            {"slab", "williams"},
                                            {"n", std::to_string(n)}}),
                    [p, &traversal, set_all](benchmark::State& state) {
                      time_trace(state, p->view(), traversal);
                      set_all(state);
                    })
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "split_axis", bvhlab::bench::register_all);
}
