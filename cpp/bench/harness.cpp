#include "harness.h"

#include <cstdio>

#include "context.h"

namespace bvhlab::bench {

void progress(const std::string& what) { std::fprintf(stderr, "  %s\n", what.c_str()); }

int run_experiment(int argc, char** argv, std::string_view experiment, RegisterFn register_all) {
  benchmark::Initialize(&argc, argv);
  ExperimentArgs args(argc, argv);
  add_context(experiment);
  std::fprintf(stderr, "%.*s: verifying every variant before timing\n", int(experiment.size()),
               experiment.data());
  register_all(args);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace bvhlab::bench
