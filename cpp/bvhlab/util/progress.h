#pragma once
// Progress through work of a known size, done on several threads: each thread adds what it has
// done, and the thread whose addition crosses a step reports it. The long builds (10^9 spheres
// take minutes) say how far they are; short ones, with no reporter, pay one branch.

#include <atomic>
#include <cstdint>
#include <functional>
#include <utility>

namespace bvhlab {

class Progress {
 public:
  /* Reports percent = 100 k / steps for k = 1..steps as `total` units of work get done. */
  Progress(uint64_t total, int steps, std::function<void(int percent)> report)
      : total_(total), steps_(steps), report_(std::move(report)) {}

  void add(uint64_t work) {
    if (total_ == 0 || steps_ <= 0) return;
    const uint64_t before = done_.fetch_add(work, std::memory_order_relaxed);
    const uint64_t after = before + work;
    for (uint64_t k = step_of(before) + 1; k <= step_of(after); ++k)
      report_(int(k * 100 / uint64_t(steps_)));
  }

 private:
  uint64_t step_of(uint64_t done) const {
    return done >= total_ ? uint64_t(steps_) : uint64_t(double(done) / double(total_) * steps_);
  }

  uint64_t total_;
  int steps_;
  std::function<void(int)> report_;
  std::atomic<uint64_t> done_{0};
};

}  // namespace bvhlab
