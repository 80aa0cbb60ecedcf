#include "host_probe.h"

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <thread>

#include "bvhlab/util/buffer.h"
#include "bvhlab/util/page_pool.h"

namespace bvhlab::bench {
namespace {

TEST(HostProbe, AllowedCpusFollowTheAffinityMask) {
  cpu_set_t saved;
  ASSERT_EQ(sched_getaffinity(0, sizeof saved, &saved), 0);
  const std::vector<int> all = allowed_cpus();
  ASSERT_FALSE(all.empty());
  ASSERT_TRUE(pin_to_cpu(all.back()));
  EXPECT_EQ(allowed_cpus(), std::vector<int>{all.back()});
  ASSERT_EQ(sched_setaffinity(0, sizeof saved, &saved), 0);
  EXPECT_EQ(allowed_cpus(), all);
}

TEST(HostProbe, SamplesOnlyGrow) {
  const HostSample before = sample_host();
  // A sleep gives the CPU away: idle time may grow, and nothing may shrink.
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const HostSample after = sample_host();
  EXPECT_GE(after.idle_seconds, before.idle_seconds);
  EXPECT_GE(after.steal_seconds, before.steal_seconds);
  EXPECT_GE(after.involuntary_switches, before.involuntary_switches);
  EXPECT_GE(after.minor_faults, before.minor_faults);
  EXPECT_GE(after.reported_kib, before.reported_kib);
  EXPECT_GE(before.idle_seconds, 0.0);
}

TEST(HostProbe, CountsTheFaultsOfFreshPages) {
  const std::size_t page = std::size_t(sysconf(_SC_PAGESIZE)), pages = 64;
  void* p = mmap(nullptr, pages * page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(p, MAP_FAILED);
  madvise(p, pages * page, MADV_NOHUGEPAGE);  // a fault a page
  const HostSample before = sample_host();
  for (std::size_t i = 0; i < pages; ++i) static_cast<volatile char*>(p)[i * page] = 1;
  const HostSample after = sample_host();
  munmap(p, pages * page);
  EXPECT_GE(after.minor_faults - before.minor_faults, std::int64_t(pages));
}

TEST(HostProbe, CountsTheBytesThePagePoolMapsAfresh) {
  release_kept_pages();
  keep_freed_pages(kPoolKeepsAtMost);
  const HostSample before = sample_host();
  { const Buffer<float> floats(std::size_t{3} << 20); }  // 12 MiB, kept when freed
  const HostSample between = sample_host();
  { const Buffer<float> again(std::size_t{3} << 20); }
  const HostSample after = sample_host();
  EXPECT_EQ(between.pool_mapped_bytes - before.pool_mapped_bytes, std::size_t{12} << 20);
  EXPECT_EQ(after.pool_mapped_bytes, between.pool_mapped_bytes);
  keep_freed_pages(0);
}

TEST(HostProbe, ReportedMemoryIsReadWhereTheKernelReportsIt) {
  const bool reports = std::ifstream("/sys/module/page_reporting/parameters/reported_kib").good();
  const HostSample s = sample_host();
  if (reports) {
    EXPECT_GE(s.reported_kib, 0);
  } else {
    EXPECT_EQ(s.reported_kib, -1);
  }
}

TEST(HostProbe, CalibrationTimesEachPartOfTheKernel) {
  const Calibration c = run_calibration();
  for (double ns : {c.compute_ns, c.cache_ns, c.memory_ns, c.branch_ns}) {
    EXPECT_TRUE(std::isfinite(ns));
    EXPECT_GT(ns, 0.0);
  }
  // 400,000 dependent multiply-adds cannot take less than 400,000 cycles: over 40 us at any
  // clock below 10 GHz; a kernel the compiler folded away would take nanoseconds.
  EXPECT_GT(c.compute_ns, 40e3);
  // 20,000 dependent loads: at least a cycle each.
  EXPECT_GT(c.cache_ns, 2e3);
  EXPECT_GT(c.memory_ns, 400.0);
  // 65,536 branches, each a compare and a jump: at least a cycle each.
  EXPECT_GT(c.branch_ns, 6e3);
  EXPECT_TRUE(std::isfinite(c.together_ratio));
  EXPECT_GT(c.together_ratio, 0.0);
}

TEST(HostProbe, TogetherRatioIsOneOnOneCpu) {
  cpu_set_t saved;
  ASSERT_EQ(sched_getaffinity(0, sizeof saved, &saved), 0);
  ASSERT_TRUE(pin_to_cpu(allowed_cpus().back()));
  const double on_one_cpu = together_ratio();
  ASSERT_EQ(sched_setaffinity(0, sizeof saved, &saved), 0);
  EXPECT_EQ(on_one_cpu, 1.0);  // nothing to share
}

TEST(HostProbe, TogetherRatioIsMeasuredOnSeveralCpus) {
  if (allowed_cpus().size() < 2) GTEST_SKIP() << "one CPU allowed";
  const double ratio = together_ratio();
  EXPECT_TRUE(std::isfinite(ratio));
  EXPECT_GT(ratio, 0.0);  // 0 would be nothing measured
}

TEST(HostProbe, TheLesserRatioIsOfTheSidesMeasured) {
  EXPECT_EQ(lesser_measured_ratio(1.1, 1.3), 1.1);
  EXPECT_EQ(lesser_measured_ratio(1.3, 1.1), 1.1);
  EXPECT_EQ(lesser_measured_ratio(0.0, 1.3), 1.3);
  EXPECT_EQ(lesser_measured_ratio(1.3, 0.0), 1.3);
  EXPECT_EQ(lesser_measured_ratio(0.0, 0.0), 0.0);
}

TEST(HostProbe, BranchCalibrationRunsOnEveryAllowedCpu) {
  std::vector<int> ran_on;
  for (const BranchCalibration& b : branch_calibrations()) {
    ran_on.push_back(b.cpu);
    EXPECT_GT(b.ns, 6e3);
  }
  EXPECT_EQ(ran_on, allowed_cpus());
  cpu_set_t saved;
  ASSERT_EQ(sched_getaffinity(0, sizeof saved, &saved), 0);
  ASSERT_TRUE(pin_to_cpu(allowed_cpus().back()));
  const std::vector<BranchCalibration> alone = branch_calibrations();
  ASSERT_EQ(sched_setaffinity(0, sizeof saved, &saved), 0);
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_EQ(alone[0].cpu, allowed_cpus().back());
}

}  // namespace
}  // namespace bvhlab::bench
