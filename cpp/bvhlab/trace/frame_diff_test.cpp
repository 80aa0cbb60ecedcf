#include "bvhlab/trace/frame_diff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "bvhlab/testing/testing.h"

namespace bvhlab {
namespace {

// A traced frame, non-square so that x and y mixed up would show, with hits and misses.
Frame traced() {
  const test::TestScene s(1000);
  Camera camera;
  camera.width = 40;
  camera.height = 28;
  return trace_frame(s.view(0), camera, test::recursive());
}

/* The first two hit pixels, row-major, on different spheres. */
std::pair<std::size_t, std::size_t> two_different_hits(const Frame& f) {
  std::size_t a = f.hits.size();
  for (std::size_t i = 0; i < f.hits.size(); ++i) {
    if (f.hits[i].prim == kNoHit) continue;
    if (a == f.hits.size()) {
      a = i;
    } else if (f.hits[i].prim != f.hits[a].prim) {
      return {a, i};
    }
  }
  ADD_FAILURE() << "no two hit pixels on different spheres";
  return {0, 0};
}

std::size_t first_of(const Frame& f, bool hit) {
  for (std::size_t i = 0; i < f.hits.size(); ++i)
    if ((f.hits[i].prim != kNoHit) == hit) return i;
  ADD_FAILURE() << "no " << (hit ? "hit" : "miss") << " in the frame";
  return 0;
}

TEST(FrameDiff, IdenticalFramesAgree) {
  const Frame f = traced();
  const FrameDiff d = diff_frames(f, f);
  EXPECT_TRUE(d.same());
  EXPECT_EQ(d.differing, 0u);
  EXPECT_EQ(d.pixels, f.hits.size());
  EXPECT_TRUE(d.first.empty());
  EXPECT_EQ(d.agreement(), 1.0);
  EXPECT_EQ(d.summary(), "0 of 1120 pixels differ");
}

// The leaf is where a tree keeps the sphere: another tree's image is the same image.
TEST(FrameDiff, TheLeafIsNotCompared) {
  const Frame f = traced();
  Frame g = f;
  for (Hit& h : g.hits) h.leaf = 7;
  EXPECT_TRUE(diff_frames(f, g).same());
}

// A miss's t means nothing.
TEST(FrameDiff, MissesAgreeWhateverTheirT) {
  const Frame f = traced();
  Frame g = f;
  g.hits[first_of(f, false)].t = 1.0f;
  EXPECT_TRUE(diff_frames(f, g).same());
}

TEST(FrameDiff, SwappedHitsAreCaughtAndNamed) {
  const Frame f = traced();
  const auto [a, b] = two_different_hits(f);
  Frame g = f;
  std::swap(g.hits[a], g.hits[b]);
  // What a checksum and a hit count see: nothing.
  ASSERT_EQ(checksum(g.hits), checksum(f.hits));
  ASSERT_EQ(hit_pixels(g.hits), hit_pixels(f.hits));

  const FrameDiff d = diff_frames(f, g);
  EXPECT_FALSE(d.same());
  EXPECT_EQ(d.differing, 2u);
  ASSERT_EQ(d.first.size(), 2u);
  EXPECT_EQ(d.first[0].x, int(a % 40));
  EXPECT_EQ(d.first[0].y, int(a / 40));
  EXPECT_EQ(d.first[0].expected.prim, f.hits[a].prim);
  EXPECT_EQ(d.first[0].got.prim, f.hits[b].prim);
  EXPECT_EQ(d.first[1].x, int(b % 40));
  EXPECT_EQ(d.first[1].y, int(b / 40));
  const std::string line = d.summary();
  EXPECT_NE(
      line.find("2 of 1120 pixels differ: (" + std::to_string(a % 40) + ", " +
                std::to_string(a / 40) + ") expected sphere " + std::to_string(f.hits[a].prim)),
      std::string::npos)
      << line;
  EXPECT_NE(line.find("got sphere " + std::to_string(f.hits[b].prim)), std::string::npos) << line;
  EXPECT_EQ(line.find('\n'), std::string::npos);
}

TEST(FrameDiff, TDifferingInItsLastBitIsCaught) {
  const Frame f = traced();
  const std::size_t i = first_of(f, true);
  Frame g = f;
  g.hits[i].t = std::nextafter(f.hits[i].t, INFINITY);
  const FrameDiff d = diff_frames(f, g);
  EXPECT_EQ(d.differing, 1u);
  ASSERT_EQ(d.first.size(), 1u);
  EXPECT_EQ(d.first[0].got.t, g.hits[i].t);
  // Nine digits tell the two floats apart in the line.
  char want[32], got[32];
  std::snprintf(want, sizeof want, "t=%.9g", double(f.hits[i].t));
  std::snprintf(got, sizeof got, "t=%.9g", double(g.hits[i].t));
  ASSERT_STRNE(want, got);
  EXPECT_NE(d.summary().find(want), std::string::npos) << d.summary();
  EXPECT_NE(d.summary().find(got), std::string::npos) << d.summary();
}

TEST(FrameDiff, MissAgainstHitIsCaughtBothWays) {
  const Frame f = traced();
  const std::size_t hit = first_of(f, true), miss = first_of(f, false);
  Frame g = f;
  g.hits[hit] = Hit{};
  g.hits[miss] = f.hits[hit];
  const FrameDiff d = diff_frames(f, g);
  EXPECT_EQ(d.differing, 2u);
  EXPECT_NE(d.summary().find("got miss"), std::string::npos) << d.summary();
  EXPECT_NE(d.summary().find("expected miss"), std::string::npos) << d.summary();
}

TEST(FrameDiff, KeepsOnlyTheFirstDifferingPixels) {
  const Frame f = traced();
  Frame g = f;
  for (Hit& h : g.hits) h = h.prim == kNoHit ? f.hits[first_of(f, true)] : Hit{};
  const FrameDiff d = diff_frames(f, g, {}, 3);
  EXPECT_EQ(d.differing, f.hits.size());
  ASSERT_EQ(d.first.size(), 3u);
  EXPECT_EQ(d.first[1].x, 1);
  EXPECT_EQ(d.first[1].y, 0);
  EXPECT_EQ(d.agreement(), 0.0);
  EXPECT_TRUE(d.summary().ends_with(", ...")) << d.summary();
}

TEST(FrameDiff, ARelativeToleranceBoundsT) {
  const Frame f = traced();
  const std::size_t i = first_of(f, true);
  Frame g = f;
  g.hits[i].t = f.hits[i].t * (1 + 1e-5f);
  EXPECT_EQ(diff_frames(f, g).differing, 1u);
  EXPECT_TRUE(diff_frames(f, g, {1e-4}).same());
  g.hits[i].t = f.hits[i].t * (1 + 1e-3f);
  EXPECT_EQ(diff_frames(f, g, {1e-4}).differing, 1u);
  // The band is for t only: another sphere never agrees.
  const auto [a, b] = two_different_hits(f);
  g = f;
  g.hits[a].prim = f.hits[b].prim;
  EXPECT_EQ(diff_frames(f, g, {1.0}).differing, 1u);
}

TEST(FrameDiff, AnAbsoluteFloorWidensTheBandForSmallT) {
  const Hit expected{0.01f, 3, 0};
  const Hit got{0.01f + 5e-5f, 3, 0};
  EXPECT_FALSE(hits_agree(expected, got, {1e-4}));
  EXPECT_TRUE(hits_agree(expected, got, {1e-4, 1e-4}));
  EXPECT_FALSE(hits_agree(expected, Hit{0.01f + 2e-4f, 3, 0}, {1e-4, 1e-4}));
  EXPECT_FALSE(hits_agree(expected, Hit{0.01f, 4, 0}, {1e-4, 1e-4}));
}

TEST(FrameDiff, AnotherSizeComparesNoPixel) {
  const Frame f = traced();
  Frame g = f;
  g.width = 28;
  g.height = 40;  // the same pixel count, transposed
  const FrameDiff d = diff_frames(f, g);
  EXPECT_FALSE(d.same_size);
  EXPECT_EQ(d.differing, f.hits.size());
  EXPECT_EQ(d.summary(), "a 28x40 frame where 40x28 was expected");
  EXPECT_FALSE(d.same());
  EXPECT_EQ(d.agreement(), 0.0);
}

TEST(FrameDiff, AnEmptyExpectedFrameDoesNotMatchAFullOne) {
  const FrameDiff d = diff_frames(Frame{}, traced());
  EXPECT_FALSE(d.same());
  EXPECT_EQ(d.agreement(), 0.0);
  EXPECT_TRUE(diff_frames(Frame{}, Frame{}).same());
}

}  // namespace
}  // namespace bvhlab
