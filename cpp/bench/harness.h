#pragma once
// The main of every experiment binary: Google Benchmark's flags, the experiment's own flags,
// the context, registration (each variant verified as it is registered), then the run.

#include <benchmark/benchmark.h>

#include <chrono>
#include <functional>
#include <string>
#include <string_view>

#include "args.h"

namespace bvhlab::bench {

/* Reads the experiment's flags, calls args.reject_unused() (before any slow work), then
   registers its benchmarks, verifying each variant's image first. */
using RegisterFn = void (*)(ExperimentArgs& args);

int run_experiment(int argc, char** argv, std::string_view experiment, RegisterFn register_all);

/* Registers one benchmark (counted, for the progress lines). */
benchmark::internal::Benchmark* add_benchmark(const std::string& name,
                                              std::function<void(benchmark::State&)> body);

/* Seconds that fn() takes, by the steady clock: for benchmark::State::SetIterationTime. */
template <class Fn>
double seconds_of(Fn&& fn) {
  const auto start = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/* One line on stderr: what is being verified or prepared, for long runs. */
void progress(const std::string& what);

}  // namespace bvhlab::bench
