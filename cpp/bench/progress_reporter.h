#pragma once
// Progress of an experiment binary: one line on stderr per finished repetition,
//   [17/48 repetitions, 3/16 benchmarks done]
// which experiments/run.py reads for the whole run's progress; the JSON file gets every detail.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bvhlab::bench {

/* Counts repetitions as they finish, which Google Benchmark 1.7.1 does not say: with random
   interleaving it reports a benchmark only after its last repetition. How 1.7.1 runs one (seen
   in its runs, by a body printing each call): a benchmark's first repetition calls the body
   with growing iteration counts, one call right after the other, until the time suffices;
   each later repetition is one call with that final count. So a call is a new repetition
   unless it is the same benchmark as the call before with more iterations, and it ends the
   repetition before it. */
class RepetitionCounter {
 public:
  void add(const std::string& benchmark);
  void expect_repetitions(std::size_t repetitions) { repetitions_ = repetitions; }

  /* `benchmark`'s body is about to run `iterations` iterations; true if a repetition ended. */
  bool starting(const std::string& benchmark, std::int64_t iterations);
  /* Google Benchmark reported `runs` repetitions of `benchmark`, so all of them are done;
     true if that finished one the calls had not yet shown finished. */
  bool reported(const std::string& benchmark, std::size_t runs);

  std::size_t repetitions() const { return repetitions_; }
  std::size_t repetitions_done() const { return repetitions_done_; }
  std::size_t repetitions_total() const { return done_.size() * repetitions_; }
  std::size_t benchmarks_done() const { return benchmarks_done_; }
  std::size_t benchmarks_total() const { return done_.size(); }

 private:
  struct Call {
    std::string benchmark;
    std::int64_t iterations;
  };
  void finish_running();

  std::map<std::string, std::size_t> done_;  // finished repetitions of each benchmark
  std::optional<Call> running_;              // the call whose repetition has not yet ended
  std::size_t repetitions_ = 1;
  std::size_t repetitions_done_ = 0;
  std::size_t benchmarks_done_ = 0;
};

/* The body, wrapped to count its repetitions in the progress lines. */
std::function<void(benchmark::State&)> counted(const std::string& name,
                                               std::function<void(benchmark::State&)> body);

/* The console reporter: a line saying what will be timed, then the progress lines and errors;
   Google Benchmark's wide table is left out. */
class ProgressReporter : public benchmark::BenchmarkReporter {
 public:
  explicit ProgressReporter(std::size_t repetitions);

  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& runs) override;
};

}  // namespace bvhlab::bench
