// The box-test ablation's traversal (traversals.h's box_test_twice_traversal): recursive/williams
// with every box test made twice must go exactly where recursive/williams goes, and must be no
// line of the registry, so that no experiment takes it for a traversal or a box test.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <string_view>
#include <vector>

#include "bvhlab/testing/testing.h"
#include "bvhlab/trace/trace.h"
#include "bvhlab/trace/traversals.h"

namespace bvhlab {
namespace {

const Traversal& twice() {
  return box_test_twice_traversal();
}

const Traversal& williams() {
  return *find_traversal("recursive", "williams");
}

void expect_same_hits(const std::vector<Hit>& want, const std::vector<Hit>& got) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    ASSERT_TRUE(got[i].prim == want[i].prim &&
                std::bit_cast<uint32_t>(got[i].t) == std::bit_cast<uint32_t>(want[i].t))
        << "ray " << i << ": " << got[i].prim << " vs " << want[i].prim;
}

TEST(BoxTestTwice, ImageIsRecursiveWilliamsImage) {
  for (const uint32_t n : {1u, 9u, 1000u, 4096u}) {
    SCOPED_TRACE(testing::Message() << "n=" << n);
    const test::TestScene s(n);
    const Frame want = trace_frame(s.view(0), test::small_camera(), williams());
    for (const int threads : {1, 2}) {
      const Frame got = trace_frame(s.view(0), test::small_camera(), twice(), threads);
      EXPECT_EQ(got.width, want.width);
      EXPECT_EQ(got.height, want.height);
      expect_same_hits(want.hits, got.hits);
    }
    EXPECT_GT(hit_pixels(want.hits), 0u);
  }
}

// Grazing, axis-parallel and corner rays, cut intervals, both queries; the counting
// instantiation counts a box once, as recursive/williams does, so the benchmark's counters are
// the same.
TEST(BoxTestTwice, HardRaysAndCountersAreRecursiveWilliams) {
  const test::TestScene s(1000);
  const std::vector<Ray> rays = test::hard_rays(s.spheres, 1000);
  for (const Query q : kQueries) {
    SCOPED_TRACE(kQueryNames[int(q)]);
    expect_same_hits(test::trace_all(williams(), s.view(0), rays, q),
                     test::trace_all(twice(), s.view(0), rays, q));
    std::vector<TraversalStats> want_work, got_work;
    expect_same_hits(test::trace_all_counted(williams(), s.view(0), rays, q, want_work),
                     test::trace_all_counted(twice(), s.view(0), rays, q, got_work));
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(got_work[i].box_tests, want_work[i].box_tests) << "ray " << i;
      ASSERT_EQ(got_work[i].sphere_tests, want_work[i].sphere_tests) << "ray " << i;
      ASSERT_EQ(got_work[i].nodes_visited, want_work[i].nodes_visited) << "ray " << i;
    }
  }
}

TEST(BoxTestTwice, IsNoLineOfTheRegistry) {
  EXPECT_EQ(twice().tree, TreeKind::homework);
  EXPECT_TRUE(twice().counts());
  for (const Traversal& t : traversals()) {
    EXPECT_NE(&t, &twice());
    EXPECT_NE(t.trace, twice().trace) << t.name << "/" << t.slab;
    EXPECT_NE(t.trace_counted, twice().trace_counted) << t.name << "/" << t.slab;
  }
  const std::vector<std::string_view> names = all_traversal_names();
  EXPECT_EQ(std::count(names.begin(), names.end(), twice().name), 0);
  EXPECT_EQ(find_traversal(twice().name), nullptr);
  EXPECT_EQ(find_traversal("recursive", twice().slab), nullptr);
  const std::vector<std::string_view> slabs = slab_names();
  EXPECT_EQ(std::count(slabs.begin(), slabs.end(), twice().slab), 0);
  EXPECT_FALSE(takes_slab(twice().name));
}

}  // namespace
}  // namespace bvhlab
