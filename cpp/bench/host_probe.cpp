#include "host_probe.h"

#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <barrier>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>

#include <benchmark/benchmark.h>

#include "bvhlab/util/page_pool.h"

namespace bvhlab::bench {

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
    if (CPU_ISSET(cpu, &set)) cpus.push_back(cpu);
  return cpus;
}

bool pin_to_cpu(int cpu) {
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  return sched_setaffinity(0, sizeof one, &one) == 0;
}

HostSample sample_host() {
  static const std::vector<int> cpus = allowed_cpus();
  static const double tick = 1.0 / double(sysconf(_SC_CLK_TCK));
  HostSample s;
  std::ifstream stat("/proc/stat");
  for (std::string line; std::getline(stat, line);) {
    int cpu = -1;
    if (std::sscanf(line.c_str(), "cpu%d", &cpu) != 1) continue;  // the "cpu " total too
    bool mine = false;
    for (int c : cpus) mine = mine || c == cpu;
    if (!mine) continue;
    std::istringstream fields(line.substr(line.find(' ')));
    // user nice system idle iowait irq softirq steal
    std::uint64_t v[8] = {};
    for (auto& x : v) fields >> x;
    s.idle_seconds += double(v[3]) * tick;
    s.steal_seconds += double(v[7]) * tick;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  s.involuntary_switches = usage.ru_nivcsw;
  s.minor_faults = usage.ru_minflt;
  std::ifstream reported("/sys/module/page_reporting/parameters/reported_kib");
  if (std::int64_t kib = 0; reported >> kib) s.reported_kib = kib;
  s.pool_mapped_bytes = mapped_page_bytes();
  return s;
}

namespace {

constexpr std::size_t kChainSteps = 400000;
constexpr std::size_t kCacheSteps = 20000;  // a 4 MiB ring: past L2, within the shared cache
constexpr std::size_t kMemorySteps = 4000;  // a 64 MiB ring, a new part each time: memory
constexpr std::size_t kBranchBits = 1 << 14;
constexpr int kBranchPasses = 4;

/* A ring of 2^bits slots, slot i holding the next: (a i + c) mod 2^bits, a single cycle by the
   Hull-Dobell theorem (c odd, a = 1 mod 4). Each load's address depends on the one before and
   the jumps look random, so neither the out-of-order core nor a prefetcher can run ahead. */
std::vector<std::uint32_t> ring_of(unsigned bits) {
  std::vector<std::uint32_t> next(std::size_t(1) << bits);
  const std::uint32_t mask = std::uint32_t(next.size() - 1);
  for (std::size_t i = 0; i < next.size(); ++i)
    next[i] = std::uint32_t((1664525u * std::uint32_t(i) + 1013904223u) & mask);
  return next;
}

std::uint32_t chase(const std::vector<std::uint32_t>& ring, std::uint32_t at, std::size_t steps) {
  for (std::size_t i = 0; i < steps; ++i) at = ring[at];
  return at;
}

/* Random bits, one a byte: the low bit of the standard's mt19937 from seed 1, the same
   everywhere. */
std::vector<std::uint8_t> branch_bits() {
  std::vector<std::uint8_t> bits(kBranchBits);
  std::mt19937 random(1);
  for (auto& b : bits) b = std::uint8_t(random() & 1);
  return bits;
}

/* A branch taken or not as the bits say; the sum kept live each step so that the compiler
   keeps the branch rather than a conditional move. Never inlined: the predictor learns a branch
   at its address, and every run must be of the one copy. */
[[gnu::noinline]] std::uint64_t follow(const std::vector<std::uint8_t>& bits) {
  std::uint64_t sum = 0;
  for (int pass = 0; pass < kBranchPasses; ++pass) {
    for (std::size_t i = 0; i < bits.size(); ++i) {
      if (bits[i])
        sum += i;
      else
        sum ^= i;
      benchmark::DoNotOptimize(sum);
    }
  }
  return sum;
}

/* 128 lanes of a multiply then an add (-ffp-contract=off, cpp/CMakeLists.txt, keeps them two), so
   many independent chains that the core's multiply and add units bound them, not the chain's
   latency: as compiled here, with AVX-512, 128 lanes take the same time a lane as 256, while 64
   take half as long again (latency-bound). A busy sibling takes those units. About 4.5 ms, one
   run: longer than a scheduler's slice, so that vCPUs run in turns on one core slow it too (the
   least of short runs would be of runs that had the core to themselves). */
constexpr int kMultiplyAddLanes = 128;
constexpr std::size_t kMultiplyAddSteps = 2000000;

[[gnu::noinline]] double multiply_adds() {
  double lanes[kMultiplyAddLanes];
  for (int k = 0; k < kMultiplyAddLanes; ++k) lanes[k] = 1.0 + 1e-3 * k;
  for (std::size_t i = 0; i < kMultiplyAddSteps; ++i)
    for (double& x : lanes) x = x * 0.999999 + 1e-6;
  double sum = 0;
  for (const double x : lanes) sum += x;
  return sum;
}

template <class Fn>
double nanoseconds_of(Fn&& fn) {
  const auto start = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
}

/* The least of `runs` timings of fn: an interrupt in one is the timer's noise, a slow host
   slows them all. */
template <class Fn>
double least_of(int runs, Fn&& fn) {
  double least = 1e300;
  for (int i = 0; i < runs; ++i) least = std::min(least, nanoseconds_of(fn));
  return least;
}

}  // namespace

Calibration run_calibration() {
  static const std::vector<std::uint32_t> cache_ring = ring_of(20);
  static const std::vector<std::uint32_t> memory_ring = ring_of(24);
  static std::uint32_t memory_at = 0;
  Calibration c{};
  c.compute_ns = nanoseconds_of([] {
    double x = 1.0;
    for (std::size_t i = 0; i < kChainSteps; ++i) {
      x = x * 0.999999 + 1e-6;
      benchmark::DoNotOptimize(x);
    }
  });
  // Once to bring its lines into the caches, whatever the benchmark left there, then timed.
  benchmark::DoNotOptimize(chase(cache_ring, 0, kCacheSteps));
  c.cache_ns = least_of(3, [&] { benchmark::DoNotOptimize(chase(cache_ring, 0, kCacheSteps)); });
  c.memory_ns = nanoseconds_of([&] { memory_at = chase(memory_ring, memory_at, kMemorySteps); });
  benchmark::DoNotOptimize(memory_at);
  for (const BranchCalibration& b : branch_calibrations())
    c.branch_ns = std::max(c.branch_ns, b.ns);
  c.together_ratio = together_ratio();
  return c;
}

double together_ratio() {
  const std::vector<int> cpus = allowed_cpus();
  if (cpus.empty()) return 0.0;  // the mask unread: nothing measured
  if (cpus.size() == 1) return 1.0;
  const auto kernel = [] { benchmark::DoNotOptimize(multiply_adds()); };
  std::vector<double> alone(cpus.size(), 0.0), together(cpus.size(), 0.0);
  // Where the kernel refuses a pin a thread runs where it is put: a blunter ratio, not none.
  try {
    for (std::size_t i = 0; i < cpus.size(); ++i) {
      std::thread([&] {
        pin_to_cpu(cpus[i]);
        alone[i] = nanoseconds_of(kernel);
      }).join();
    }
  } catch (...) {
    return 0.0;
  }
  // Each thread's time runs from the moment all are released, not from when it first runs: a
  // thread that waits for the other's turn to end is timed waiting.
  std::chrono::steady_clock::time_point released;
  std::barrier start_together(std::ptrdiff_t(cpus.size()),
                              [&]() noexcept { released = std::chrono::steady_clock::now(); });
  std::vector<std::jthread> threads;
  try {
    threads.reserve(cpus.size());
    for (std::size_t i = 0; i < cpus.size(); ++i) {
      threads.emplace_back([&, i] {
        pin_to_cpu(cpus[i]);
        start_together.arrive_and_wait();
        kernel();
        together[i] =
            std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - released)
                .count();
      });
    }
  } catch (...) {
    // The threads started wait for those that are not: arrive for them, and they end.
    for (std::size_t i = threads.size(); i < cpus.size(); ++i) start_together.arrive_and_drop();
    return 0.0;
  }
  threads.clear();  // joined
  double ratio = 0.0;
  for (std::size_t i = 0; i < cpus.size(); ++i) ratio = std::max(ratio, together[i] / alone[i]);
  return ratio;
}

double lesser_measured_ratio(double a, double b) {
  if (a == 0) return b;
  if (b == 0) return a;
  return std::min(a, b);
}

std::vector<BranchCalibration> branch_calibrations() {
  static const std::vector<std::uint8_t> bits = branch_bits();
  // The predictor relearns the bits over a few runs, whatever the benchmark taught it: those
  // are not timed, then the least of five.
  const auto here = [&] {
    for (int i = 0; i < 3; ++i) benchmark::DoNotOptimize(follow(bits));
    const double ns = least_of(5, [&] { benchmark::DoNotOptimize(follow(bits)); });
    return BranchCalibration{sched_getcpu(), ns};
  };
  const std::vector<int> cpus = allowed_cpus();
  if (cpus.size() <= 1) return {here()};
  std::vector<BranchCalibration> each;
  for (const int cpu : cpus) {
    std::optional<BranchCalibration> on_cpu;
    try {
      std::thread([&] {
        if (pin_to_cpu(cpu)) on_cpu = here();
      }).join();
    } catch (const std::system_error&) {
      // No thread to spare: the other CPUs' times, or this thread's below.
    }
    if (on_cpu) each.push_back(*on_cpu);
  }
  // Pinned nowhere (a CPU gone offline, say): this thread's CPU rather than no time at all.
  if (each.empty()) each.push_back(here());
  return each;
}

}  // namespace bvhlab::bench
