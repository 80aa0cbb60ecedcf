#pragma once
// A console reporter for long runs: one short line per repetition, "[done/total] name time",
// instead of Google Benchmark's wide table; the JSON file gets every detail regardless.

#include <benchmark/benchmark.h>

#include <cstddef>

namespace bvhlab::bench {

class ProgressReporter : public benchmark::BenchmarkReporter {
 public:
  explicit ProgressReporter(std::size_t total_runs) : total_(total_runs) {}

  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& runs) override;

 private:
  std::size_t total_;
  std::size_t done_ = 0;
};

}  // namespace bvhlab::bench
