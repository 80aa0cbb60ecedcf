// The homework: "I suspect this could be improved somewhat by writing a non-recursive algorithm.
// This, however, could be a little tricky." The recursive traversal against an explicit stack in
// the same order, and against two near-child-first orders (by the ray's sign on the split axis,
// and by entry distance); the same image first, then the time and the nodes visited.

#include "bench/harness.h"
#include "bench/timed.h"

namespace bvhlab::bench {
namespace {

void register_all(ExperimentArgs& args) {
  const auto sizes = args.integers("spheres", {10000, 1000000, 10000000}, 1, Node::kMaxPrims - 1);
  const auto names = args.words("traversals", registered_traversals(TreeKind::homework));
  args.reject_unused();
  supported_traversals(names, TreeKind::homework);  // known names of the homework tree only
  for (const uint64_t n : sizes) {
    progress("N = " + std::to_string(n) + ": every traversal's image and counts");
    auto p = std::make_shared<Prepared>(prepare(n, "homework"));
    for (const std::string& name : names) {
      const Traversal& traversal = traversal_named(name);
      require_reference_image(name, n, trace_frame(p->view(), Camera{}, traversal));
      const TreeCounters counters = tree_counters(*p, traversal);
      add_benchmark(bench_name("BM_Trace", {{"builder", "homework"},
                                            {"traversal", name},
                                            {"slab", "williams"},
                                            {"n", std::to_string(n)}}),
                    [p, &traversal, counters](benchmark::State& state) {
                      time_trace(state, p->view(), traversal);
                      set_counters(state, counters);
                    })
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "traversal", bvhlab::bench::register_all);
}
