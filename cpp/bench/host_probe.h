#pragma once
// What the host did to one repetition: a calibration kernel's time right after it, and the
// steal, idle, involuntary context switches and minor page faults during it. A shared VM's speed
// drifts from minute to minute and /proc/stat need not show steal; a fixed kernel timed in the same
// process does show a slowed host, so the analysis can reject the repetitions it disturbed.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bvhlab::bench {

/* Steal and idle time of the CPUs this process may run on, its involuntary switches, and its
   minor page faults (mostly fresh pages the kernel maps and zeroes: in a VM a dear part of a
   build that allocates, and one that depends on what the allocator kept from the benchmarks
   before). A repetition's are those of all its iterations and of its untimed setup. And the
   KiB of free memory the kernel has reported to the hypervisor (free page reporting), -1 where
   it reports none: the host takes such pages back, and backs them anew when they are next
   touched, maybe with small pages, which slow a memory-bound build on huge pages. And the
   bytes the page pool (bvhlab/util/page_pool.h) has mapped afresh: a cold build's fresh
   buffers, or a build that found no kept block from the builds before it. */
struct HostSample {
  double steal_seconds = 0, idle_seconds = 0;
  std::int64_t involuntary_switches = 0, minor_faults = 0, reported_kib = -1;
  std::size_t pool_mapped_bytes = 0;
};
HostSample sample_host();

/* Nanoseconds of the calibration kernel, a few milliseconds in all on one CPU, about 15 ms on two
   (together_ratio()): a fixed dependent arithmetic chain (the core's speed); a pointer chase
   through the same 20,000 cache lines of a 4 MiB ring, brought into the caches first, the least of
   three (the shared cache's speed); one through 4,000 lines of a 64 MiB ring not read for long
   (the memory's latency); and a loop whose branch follows the same 16 Ki random bits four times,
   after three untimed runs the least of five (the branch predictor's: it learns the bits to under
   half a nanosecond a branch, and in this VM's slow spells, which slow a trace by half, it takes
   twice as long: the index that follows them). The branch loop runs on every CPU the process may
   use, the greatest kept: the host can slow one vCPU and not the other, and a repetition on two
   threads is as slow as the slower. And the ratio together_ratio() returns. */
struct Calibration {
  double compute_ns, cache_ns, memory_ns, branch_ns, together_ratio;
};
Calibration run_calibration();

/* The branch loop's time on each CPU the process may use, a thread pinned to each in turn (on
   this thread where it may use one), and the CPU it ran on. */
struct BranchCalibration {
  int cpu;
  double ns;
};
std::vector<BranchCalibration> branch_calibrations();

/* How much the CPUs this process may use slow each other: a kernel of independent multiplies and
   adds (bound by the core's throughput, not its latency), about 4.5 ms, timed on every CPU at
   once over its time on each alone; the greatest ratio over the CPUs, 1 on one CPU, and 0 where
   a thread could not be started or the affinity mask not read (nothing measured). Quick runs
   here give 0.74-1.04. Where the host runs both vCPUs on one core, each alone (and so every
   calibration on one CPU at a time) runs at full speed and both at once slower: two threads
   taking turns on one vCPU make it 1.90-2.07 here; a busy SMT sibling is expected to raise it
   too, as it shares the units the kernel is bound by. */
double together_ratio();
/* The lesser of two such ratios, of those measured: a side not measured (0) gives way. */
double lesser_measured_ratio(double a, double b);

/* The CPUs this process may run on (its affinity mask). */
std::vector<int> allowed_cpus();
/* Pins the calling thread to `cpu` alone; false where the kernel refuses. */
bool pin_to_cpu(int cpu);

}  // namespace bvhlab::bench
