#include "embree/embree_device.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <thread>

#include "embree/embree_stats.h"

namespace bvhlab::embree {
namespace {

TEST(EmbreeDevice, QualityNamesRoundTrip) {
  for (const Quality q : {Quality::low, Quality::medium, Quality::high})
    EXPECT_EQ(quality_named(quality_name(q)), q);
  EXPECT_THROW(quality_named("best"), std::invalid_argument);
}

TEST(EmbreeDevice, ConfigStringNamesThreadsAndVerbosity) {
  EXPECT_EQ(device_config_string({}), "threads=1,verbose=0");
  EXPECT_EQ(device_config_string({Quality::high, 0, true}), "threads=0,verbose=2");
  EXPECT_THROW(device_config_string({Quality::high, -1, false}), std::invalid_argument);
}

// A failing call becomes one line naming the call, Embree's error code and its message.
TEST(EmbreeDevice, ErrorsBecomeExceptions) {
  const Device device;
  device.check("nothing");  // no error yet
  // (Debian's Embree keeps its assertions, so the error must be one Embree checks, not asserts.)
  EXPECT_EQ(rtcNewGeometry(device.get(), RTCGeometryType(999)), nullptr);
  try {
    device.check("rtcNewGeometry");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what, "Embree rtcNewGeometry: RTC_ERROR_UNKNOWN: invalid geometry type");
  }
  device.check("after");  // reading the error cleared it
}

// Embree keeps each thread's error apart, so a batch traced on worker threads must still be
// checked from the thread that asked for it: the first error since the last check, from any
// thread, by any copy of the device.
TEST(EmbreeDevice, ErrorsOfOtherThreadsReachTheCheck) {
  const Device device;
  const Device copy = device;
  std::jthread([&] { rtcNewGeometry(device.get(), RTCGeometryType(999)); }).join();
  // A second error, on another thread: the first is the one reported.
  std::jthread([&] { rtcGetDeviceProperty(device.get(), RTCDeviceProperty(12345)); }).join();
  try {
    copy.check("rtcNewGeometry");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "Embree rtcNewGeometry: RTC_ERROR_UNKNOWN: invalid geometry type");
  }
  device.check("after");
}

TEST(EmbreeDevice, CopiesShareTheDevice) {
  Device a;
  const Device b = a;
  EXPECT_EQ(a.get(), b.get());
  Device c(std::move(a));
  EXPECT_EQ(c.get(), b.get());
  EXPECT_EQ(a.get(), nullptr);  // NOLINT(bugprone-use-after-move): moved from, as documented
}

// The lines Embree 3.13.5 prints for a 1000-sphere tree at verbose=2.
constexpr char kLog[] = R"(building BVH8<curve8v> using avx::BVH8HairBuilderSAH ...
finished BVH8<curve8v> : 1.02901ms, 0.971804 Mprim/s, 0.0245672 GB/s
  primitives = 1000, vertices = 0, depth = 3
  total            : sah =   9.621 (100.00%), #bytes =    0.11 MB (100.00%), #nodes =     206 ( 80.12% filled), #bytes/prim = 108.27
  getAABBNodes     : sah =   6.123 ( 63.64%), #bytes =    0.02 MB ( 14.90%), #nodes =      63 ( 40.67% filled), #bytes/prim =  16.13
  leaves           : sah =   3.498 ( 36.36%), #bytes =    0.09 MB ( 85.10%), #nodes =     143 (100.00% filled), #bytes/prim =  92.15
    histogram      : 100.00%   0.00%   0.00%   0.00%   0.00%   0.00%   0.00%   0.00%
)";

TEST(EmbreeStats, ParsesEmbreesVerboseLines) {
  const auto s = parse_tree_stats(kLog);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->accel, "BVH8<curve8v>");
  EXPECT_EQ(s->builder, "avx::BVH8HairBuilderSAH");
  EXPECT_EQ(s->primitives, 1000u);
  EXPECT_EQ(s->depth, 3u);
  EXPECT_DOUBLE_EQ(s->sah, 9.621);
  EXPECT_DOUBLE_EQ(s->leaf_sah, 3.498);
  EXPECT_EQ(s->nodes, 206u);
  EXPECT_EQ(s->leaves, 143u);
  EXPECT_DOUBLE_EQ(s->bytes_per_prim, 108.27);
}

TEST(EmbreeStats, NoStatisticsWithoutABuild) {
  EXPECT_FALSE(parse_tree_stats("").has_value());
  EXPECT_FALSE(
      parse_tree_stats("Embree Ray Tracing Kernels 3.13.5\n  verbosity = 2\n").has_value());
  const std::string cut(kLog, std::string_view(kLog).find("  total"));
  EXPECT_FALSE(parse_tree_stats(cut).has_value());
}

}  // namespace
}  // namespace bvhlab::embree
