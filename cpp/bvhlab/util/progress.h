#pragma once
// Progress through work of a known size, done on several threads: each thread adds what it has
// done, and a thread whose addition crosses a step reports, under a lock, every step not yet
// reported, so that they come once each and in order. The long builds (10^9 spheres
// take minutes) say how far they are; short ones, with no reporter, pay one branch.

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <utility>

namespace bvhlab {

class Progress {
 public:
  /* Reports percent = 100 k / steps for k = 1..steps, in order and once each, as `total` units
     of work get done. */
  Progress(uint64_t total, int steps, std::function<void(int percent)> report)
      : total_(total), steps_(steps), report_(std::move(report)) {}

  void add(uint64_t work) {
    if (total_ == 0 || steps_ <= 0) return;
    const uint64_t after = done_.fetch_add(work, std::memory_order_relaxed) + work;
    if (step_of(after) <= told_.load(std::memory_order_relaxed)) return;
    // Whoever tells, tells every step up to the work done by now, so the steps come in order.
    const std::lock_guard lock(telling_);
    const uint64_t now = step_of(done_.load(std::memory_order_relaxed));
    for (uint64_t k = told_.load(std::memory_order_relaxed) + 1; k <= now; ++k) {
      report_(int(k * 100 / uint64_t(steps_)));
      told_.store(k, std::memory_order_relaxed);
    }
  }

 private:
  uint64_t step_of(uint64_t done) const {
    return done >= total_ ? uint64_t(steps_) : uint64_t(double(done) / double(total_) * steps_);
  }

  uint64_t total_;
  int steps_;
  std::function<void(int)> report_;
  std::atomic<uint64_t> done_{0};
  std::atomic<uint64_t> told_{0};  // steps reported
  std::mutex telling_;
};

}  // namespace bvhlab
