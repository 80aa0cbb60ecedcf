#include "progress_reporter.h"

#include <cstdio>

namespace bvhlab::bench {

bool ProgressReporter::ReportContext(const Context&) {
  std::fprintf(stdout, "timing %zu runs (benchmarks x repetitions), in random order\n", total_);
  return true;
}

void ProgressReporter::ReportRuns(const std::vector<Run>& runs) {
  for (const Run& run : runs) {
    if (run.error_occurred) {
      std::fprintf(stdout, "  error in %s: %s\n", run.benchmark_name().c_str(),
                   run.error_message.c_str());
      continue;
    }
    if (run.run_type != Run::RT_Iteration) continue;
    ++done_;
    std::fprintf(stdout, "  [%zu/%zu] %s  %.4g %s\n", done_, total_, run.benchmark_name().c_str(),
                 run.GetAdjustedRealTime(), benchmark::GetTimeUnitString(run.time_unit));
  }
  std::fflush(stdout);
}

}  // namespace bvhlab::bench
