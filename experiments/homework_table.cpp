// The homework's table: preprocessing (the build) and ray tracing timed apart, in the homework's
// configuration (quickselect, cutoff 8, cycling axes, recursive traversal, Williams box test),
// for its rows N = 1 ... 5*10^5 and the 10^6 and 10^7 it could not run.

#include "bench/harness.h"
#include "bench/timed.h"

namespace bvhlab::bench {
namespace {

void register_all(ExperimentArgs& args) {
  const auto sizes =
      args.integers("spheres", {1, 10, 100, 1000, 10000, 100000, 500000, 1000000, 10000000}, 1,
                    Node::kMaxPrims - 1);
  const auto modes = args.words("modes", {"cold", "cold4k", "warm"});
  // 4 KiB pages only up to this N: they show the cost of page faults at every size below, and
  // a cold4k build at 10^7 takes seconds each.
  const uint64_t small_pages_max = args.integers("cold4k_max_spheres", {UINT64_MAX}).front();
  args.reject_unused();
  const BuilderInfo& builder = builder_named("homework");
  const Traversal& traversal = traversal_named("recursive");
  for (const uint64_t n : sizes) {
    progress("N = " + std::to_string(n) + ": reference image and tree");
    auto prepared = std::make_shared<Prepared>(prepare(n, builder.name));
    require_reference_image("homework/recursive/williams", n,
                            trace_frame(prepared->view(), Camera{}, traversal));
    const TreeCounters counters = tree_counters(*prepared, traversal);
    for (const std::string& mode : modes) {
      const BuildMode m = build_mode_named(mode);
      if (m == BuildMode::cold4k && n > small_pages_max) continue;
      add_benchmark(
          bench_name(
              "BM_Build",
              {{"builder", "homework"}, {"cutoff", "8"}, {"mode", mode}, {"n", std::to_string(n)}}),
          [n, &builder, m, counters](benchmark::State& state) {
            time_build(state, n, builder, BuildConfig{}, m);
            set_counters(state, counters);
          })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    }
    add_benchmark(bench_name("BM_Trace", {{"builder", "homework"},
                                          {"traversal", "recursive"},
                                          {"slab", "williams"},
                                          {"n", std::to_string(n)}}),
                  [prepared, &traversal, counters](benchmark::State& state) {
                    time_trace(state, prepared->view(), traversal);
                    set_counters(state, counters);
                  })
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "homework_table", bvhlab::bench::register_all);
}
