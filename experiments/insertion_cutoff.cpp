// The homework: "Empirically it seemed the best breakpoint was when the chunk size got down to
// 8." Build time for each insertion-sort cutoff, and quickselect alone on random float keys, so
// the cutoff's effect shows apart from the rest of the build. Every cutoff builds the same tree.

#include <algorithm>
#include <functional>

#include "bench/harness.h"
#include "bench/timed.h"
#include "bvhlab/geom/rng.h"

namespace bvhlab::bench {
namespace {

/* Times quickselect of the median of n random floats; each iteration starts from the same keys. */
void time_select(benchmark::State& state, std::size_t n, std::size_t cutoff) {
  SplitMix64 rng(kDefaultSeed);
  std::vector<float> keys(n);
  for (float& k : keys) k = rng.next_float();
  std::vector<float> work(n);
  for (auto _ : state) {
    std::copy(keys.begin(), keys.end(), work.begin());
    state.SetIterationTime(seconds_of(
        [&] { quickselect(std::span<float>(work), n / 2, cutoff, std::less<float>{}); }));
    benchmark::DoNotOptimize(work.data());
    benchmark::ClobberMemory();
  }
}

void register_all(ExperimentArgs& args) {
  const auto sizes = args.integers("spheres", {10000, 100000, 1000000}, 1, Node::kMaxPrims - 1);
  const auto cutoffs =
      args.integers("cutoffs", {1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 128}, 1, kMaxCutoff);
  args.reject_unused();
  const BuilderInfo& builder = builder_named("homework");
  for (const uint64_t n : sizes) {
    progress("N = " + std::to_string(n) + ": checking every cutoff gives the same image");
    for (const uint64_t cutoff : cutoffs) {
      const Prepared p = prepare(n, "homework", {cutoff});
      require_reference_image("homework/cutoff:" + std::to_string(cutoff), n,
                              trace_frame(p.view(), Camera{}, traversal_named("recursive")));
      add_benchmark(bench_name("BM_Build", {{"builder", "homework"},
                                            {"cutoff", std::to_string(cutoff)},
                                            {"mode", "warm"},
                                            {"n", std::to_string(n)}}),
                    [n, cutoff, &builder](benchmark::State& state) {
                      time_build(state, n, builder, BuildConfig{cutoff}, BuildMode::warm);
                    })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
      add_benchmark(
          bench_name("BM_Select", {{"cutoff", std::to_string(cutoff)}, {"n", std::to_string(n)}}),
          [n, cutoff](benchmark::State& state) { time_select(state, n, cutoff); })
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace
}  // namespace bvhlab::bench

int main(int argc, char** argv) {
  return bvhlab::bench::run_experiment(argc, argv, "insertion_cutoff", bvhlab::bench::register_all);
}
