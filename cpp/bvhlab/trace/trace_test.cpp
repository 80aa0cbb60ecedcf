#include "bvhlab/trace/trace.h"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

#include "bvhlab/geom/camera.h"
#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

using test::recursive;
using test::small_camera;

// Non-square, so a row-major mix-up of x and y shows.
TEST(TraceFrame, ThreadCountDoesNotChangeTheFrame) {
  const test::TestScene s(1000);
  Camera camera;
  camera.width = 80;
  camera.height = 56;
  const Frame one = trace_frame(s.view(0), camera, recursive(), 1);
  ASSERT_EQ(one.hits.size(), std::size_t(80 * 56));
  EXPECT_GT(hit_pixels(one.hits), 0u);
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      const Hit want = trace_one(recursive(), s.view(0), camera.primary_ray(x, y));
      const Hit got = one.hits[std::size_t(y) * camera.width + x];
      ASSERT_TRUE(got.prim == want.prim && got.t == want.t) << x << "," << y;
    }
  }
  for (const int threads : {2, 3, 100}) {
    const Frame many = trace_frame(s.view(0), camera, recursive(), threads);
    ASSERT_EQ(many.hits.size(), one.hits.size());
    for (std::size_t i = 0; i < one.hits.size(); ++i) {
      ASSERT_TRUE(many.hits[i].prim == one.hits[i].prim && many.hits[i].t == one.hits[i].t)
          << threads << " threads, pixel " << i;
    }
  }
}

TEST(TraceFrame, CountedGivesTheSameHitsAndPlausibleStats) {
  for (const uint32_t n : {1u, 2u, 1000u, 4096u}) {
    const test::TestScene s(n);
    const Camera camera = small_camera();
    const std::size_t pixels = std::size_t(camera.width) * camera.height;
    for (const Traversal* traversal : test::lines_of(TreeKind::homework)) {
      ASSERT_NE(traversal, nullptr);
      SCOPED_TRACE(testing::Message() << traversal->name << "/" << traversal->slab << " n=" << n);
      const Frame plain = trace_frame(s.view(0), camera, *traversal);
      for (const int threads : {1, 2}) {
        FrameCost cost;
        const Frame counted = trace_frame_counted(s.view(0), camera, *traversal, cost, threads);
        ASSERT_EQ(counted.hits.size(), pixels);
        for (std::size_t i = 0; i < pixels; ++i) {
          ASSERT_TRUE(counted.hits[i].prim == plain.hits[i].prim &&
                      counted.hits[i].t == plain.hits[i].t)
              << "pixel " << i;
        }
        const TraversalStats& t = cost.total;
        // Nodes reached are leaves (one sphere test each) and interior nodes, whose boxes were
        // tested first.
        EXPECT_GE(t.nodes_visited, t.sphere_tests);
        EXPECT_LE(t.nodes_visited, t.box_tests + t.sphere_tests);
        EXPECT_GE(t.sphere_tests, hit_pixels(plain.hits));
        ASSERT_EQ(cost.box_tests.size(), pixels);
        uint64_t sum = 0, untested = 0;
        for (const uint32_t b : cost.box_tests) {
          sum += b;
          untested += b == 0;
        }
        EXPECT_EQ(sum, t.box_tests);
        // The root's box is tested on every ray, unless the root is a leaf.
        EXPECT_EQ(untested, n == 1 ? pixels : 0);
        if (n == 1) {
          EXPECT_EQ(t.sphere_tests, pixels);
        } else if (n >= 1000) {
          EXPECT_LT(t.sphere_tests, pixels * n / 20) << "the tree culls";
        }
      }
    }
  }
}

TEST(TraceFrame, ChecksumAndHitPixels) {
  std::vector<Hit> hits(4);
  hits[1].prim = 0;
  hits[3].prim = 41;
  EXPECT_EQ(checksum(hits), 1u + 42u);  // prim + 1 a hit, 0 a miss
  EXPECT_EQ(hit_pixels(hits), 2u);
  EXPECT_EQ(checksum({}), 0u);
}

}  // namespace
}  // namespace bvhlab
