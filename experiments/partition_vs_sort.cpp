// The homework: "it seemed the partitioning method was very fast, and certainly much faster than
// sorting the array at each stage." The same tree built four ways: quickselect with median of
// three (the homework's), std::nth_element, std::sort of every subarray, and one sort per axis
// up front; every tree is checked byte for byte against the homework's before any is timed.

#include <cstring>

#include "bench/harness.h"
#include "bench/timed.h"

namespace bvhlab::bench {
namespace {

bool same_tree(const CompleteTree& a, const CompleteTree& b) {
  return a.nodes.size() == b.nodes.size() &&
         std::memcmp(a.nodes.data(), b.nodes.data(), a.bytes()) == 0;
}

void register_all(ExperimentArgs& args) {
  const auto sizes =
      args.integers("spheres", {1000, 10000, 100000, 1000000, 10000000}, 1, Node::kMaxPrims - 1);
  const auto names = args.words("builders", {"homework", "nth_element", "sort", "presort"});
  // Sorting every subarray is O(N log^2 N): at 10^7, 9 repetitions would take two minutes.
  const uint64_t sort_max = args.integers("sort_max_spheres", {UINT64_MAX}).front();
  // One sort per axis up front takes seconds a build at 10^7 (its sorts are the cost): 9
  // repetitions would be a tenth of the full profile's twelve minutes.
  const uint64_t presort_max = args.integers("presort_max_spheres", {UINT64_MAX}).front();
  args.reject_unused();
  for (const uint64_t n : sizes) {
    progress("N = " + std::to_string(n) + ": building every variant and comparing trees");
    const Prepared reference = prepare(n, "homework");
    for (const std::string& name : names) {
      if ((name == "sort" && n > sort_max) || (name == "presort" && n > presort_max)) continue;
      const BuilderInfo& builder = builder_named(name);
      const Prepared p = prepare(n, name);
      if (!same_tree(p.tree, reference.tree))
        usage_error(name + " builds another tree than homework at N=" + std::to_string(n));
      require_reference_image(name, n,
                              trace_frame(p.view(), Camera{}, traversal_named("recursive")));
      add_benchmark(
          bench_name(
              "BM_Build",
              {{"builder", name}, {"cutoff", "8"}, {"mode", "warm"}, {"n", std::to_string(n)}}),
          [n, &builder](benchmark::State& state) {
            time_build(state, n, builder, BuildConfig{}, BuildMode::warm);
          })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "partition_vs_sort",
                                       bvhlab::bench::register_all);
}
