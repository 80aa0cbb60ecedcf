#include "harness.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "bvhlab/util/page_pool.h"
#include "context.h"
#include "host_probe.h"
#include "progress_reporter.h"

namespace bvhlab::bench {

namespace {

/* --benchmark_repetitions=R from argv, before Google Benchmark consumes it; 1 if absent. */
std::size_t repetitions_flag(int argc, char** argv) {
  constexpr std::string_view flag = "--benchmark_repetitions=";
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.starts_with(flag)) return std::max(1, std::atoi(arg.substr(flag.size()).data()));
  }
  return 1;
}

}  // namespace

void progress(const std::string& what) {
  std::fprintf(stderr, "  %s\n", what.c_str());
}

benchmark::internal::Benchmark* add_benchmark(const std::string& name,
                                              std::function<void(benchmark::State&)> body) {
  return benchmark::RegisterBenchmark(name.c_str(), counted(name, std::move(body)));
}

int run_experiment(int argc, char** argv, std::string_view experiment, RegisterFn register_all) {
  const std::size_t repetitions = repetitions_flag(argc, argv);
  ExperimentArgs args(argc, argv);
  const std::string name = experiment_name(experiment);
  // Builders timed in turn share their kept pages rather than each mapping fresh ones.
  keep_freed_pages(kPoolKeepsAtMost);
  add_context(name);
  std::fprintf(stderr, "%s: verifying every variant before timing\n", name.c_str());
  register_all(args);
  run_calibration();  // its rings made and paged in before the first repetition's probe
  ProgressReporter reporter(repetitions);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace bvhlab::bench
