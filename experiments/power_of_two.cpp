// The homework: "if the number of objects is far from a power of two, there will be many long,
// thin boxes on the right side of the tree. These of course are very undesirable, as they will
// 'catch' a lot of rays that miss the contents outright." The homework tree at N = 2^k, 2^k + 1
// and between: its SAH cost, how thin its boxes are (overall and on the right spine), the box
// tests a ray makes, and the trace time.

#include "bench/harness.h"
#include "bench/timed.h"
#include "bvhlab/homework/quality.h"

namespace bvhlab::bench {
namespace {

void register_all(ExperimentArgs& args) {
  const auto sizes = args.integers("spheres", {1024, 1025, 1536, 1048576, 1048577, 1572864}, 1,
                                   Node::kMaxPrims - 1);
  args.reject_unused();
  const Traversal& traversal = traversal_named("recursive");
  for (const uint64_t n : sizes) {
    progress("N = " + std::to_string(n) + ": tree, image and quality");
    auto p = std::make_shared<Prepared>(prepare(n, "homework"));
    require_reference_image("homework", n, trace_frame(p->view(), Camera{}, traversal));
    const TreeCounters counters = tree_counters(*p, traversal);
    const TreeQuality q = tree_quality(p->tree.nodes, p->leaf_spheres);
    add_benchmark(bench_name("BM_Trace", {{"builder", "homework"},
                                          {"traversal", "recursive"},
                                          {"slab", "williams"},
                                          {"n", std::to_string(n)}}),
                  [p, &traversal, counters, q](benchmark::State& state) {
                    time_trace(state, p->view(), traversal);
                    set_counters(state, counters);
                    state.counters["sah_cost"] = q.sah_cost;
                    state.counters["area_weighted_aspect"] = q.area_weighted_aspect;
                    state.counters["thin_fraction"] = q.thin_fraction;
                    state.counters["right_spine_aspect"] = q.right_spine_aspect;
                    state.counters["right_spine_length"] = q.right_spine_length;
                  })
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "power_of_two", bvhlab::bench::register_all);
}
