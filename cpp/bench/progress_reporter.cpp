#include "progress_reporter.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <utility>

#include "host_probe.h"

namespace bvhlab::bench {

void RepetitionCounter::add(const std::string& benchmark) {
  done_.emplace(benchmark, 0);
}

void RepetitionCounter::finish_running() {
  const std::size_t done = ++done_[running_->benchmark];
  ++repetitions_done_;
  if (done == repetitions_) ++benchmarks_done_;
  running_.reset();
}

bool RepetitionCounter::starting(const std::string& benchmark, std::int64_t iterations) {
  const bool same_repetition =
      running_ && running_->benchmark == benchmark && iterations > running_->iterations;
  const bool ended = running_ && !same_repetition;
  if (ended) finish_running();
  running_ = Call{benchmark, iterations};
  return ended;
}

bool RepetitionCounter::reported(const std::string& benchmark, std::size_t runs) {
  if (running_ && running_->benchmark == benchmark) running_.reset();
  std::size_t& done = done_[benchmark];
  if (done >= runs) return false;
  repetitions_done_ += runs - done;
  if (done < repetitions_ && runs >= repetitions_) ++benchmarks_done_;
  done = runs;
  return true;
}

namespace {

RepetitionCounter& counter() {
  static RepetitionCounter the_counter;
  return the_counter;
}

void print_progress() {
  const RepetitionCounter& c = counter();
  std::fprintf(stderr, "  [%zu/%zu repetitions, %zu/%zu benchmarks done]\n", c.repetitions_done(),
               c.repetitions_total(), c.benchmarks_done(), c.benchmarks_total());
  std::fflush(stderr);
}

const auto process_start = std::chrono::steady_clock::now();

double seconds_since_start() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - process_start).count();
}

/* The host's part in the repetition that just ended, as counters of its own (names starting
   host_), after its timed loop: they cost the measurement nothing. A calibration is the lesser of
   the runs just before and just after the repetition (high only when the host was slow on both
   sides of it, not for a spike of a millisecond in one; the CPUs' ratio together to alone too,
   since any thread that wakes while both CPUs run the kernel raises it, or the one side measured),
   except the branch predictor's, the index of the host's slow spells: the greater, since a spell
   of a few seconds that began or ended during the repetition slowed it. */
void record_host(benchmark::State& state, double started, const HostSample& before,
                 const Calibration& before_calibration) {
  const double wall = seconds_since_start() - started;
  const HostSample after = sample_host();
  const Calibration after_calibration = run_calibration();
  state.counters["host_started_s"] = started;
  state.counters["host_wall_s"] = wall;
  state.counters["host_calibration_compute_ns"] =
      std::min(before_calibration.compute_ns, after_calibration.compute_ns);
  state.counters["host_calibration_cache_ns"] =
      std::min(before_calibration.cache_ns, after_calibration.cache_ns);
  state.counters["host_calibration_memory_ns"] =
      std::min(before_calibration.memory_ns, after_calibration.memory_ns);
  state.counters["host_calibration_branch_ns"] =
      std::max(before_calibration.branch_ns, after_calibration.branch_ns);
  state.counters["host_calibration_together_ratio"] =
      lesser_measured_ratio(before_calibration.together_ratio, after_calibration.together_ratio);
  state.counters["host_steal_s"] = after.steal_seconds - before.steal_seconds;
  state.counters["host_idle_s"] = after.idle_seconds - before.idle_seconds;
  state.counters["host_involuntary_switches"] =
      double(after.involuntary_switches - before.involuntary_switches);
  state.counters["host_minor_faults"] = double(after.minor_faults - before.minor_faults);
  if (before.reported_kib >= 0 && after.reported_kib >= 0)
    state.counters["host_reported_kib"] = double(after.reported_kib - before.reported_kib);
  state.counters["host_fresh_pages_mib"] =
      double(after.pool_mapped_bytes - before.pool_mapped_bytes) / double(1 << 20);
}

}  // namespace

std::function<void(benchmark::State&)> counted(const std::string& name,
                                               std::function<void(benchmark::State&)> body) {
  counter().add(name);
  return [name, body = std::move(body)](benchmark::State& state) {
    // Printed before the timed loop starts, so it costs the measurement nothing.
    if (state.thread_index() == 0 && counter().starting(name, state.max_iterations)) {
      print_progress();
    }
    const Calibration before_calibration = run_calibration();
    const double started = seconds_since_start();
    const HostSample before = sample_host();
    body(state);
    if (state.thread_index() == 0) record_host(state, started, before, before_calibration);
  };
}

ProgressReporter::ProgressReporter(std::size_t repetitions) {
  counter().expect_repetitions(repetitions);
}

bool ProgressReporter::ReportContext(const Context&) {
  const RepetitionCounter& c = counter();
  std::fprintf(stderr, "timing %zu benchmarks x %zu repetitions, in random order\n",
               c.benchmarks_total(), c.repetitions());
  return true;
}

void ProgressReporter::ReportRuns(const std::vector<Run>& runs) {
  std::map<std::string, std::size_t> repetitions;
  for (const Run& run : runs) {
    if (run.error_occurred) {
      std::fprintf(stderr, "  error in %s: %s\n", run.benchmark_name().c_str(),
                   run.error_message.c_str());
    }
    if (run.run_type == Run::RT_Iteration) ++repetitions[run.run_name.function_name];
  }
  bool changed = false;
  for (const auto& [name, count] : repetitions)
    changed = counter().reported(name, count) || changed;
  if (changed) print_progress();
}

}  // namespace bvhlab::bench
