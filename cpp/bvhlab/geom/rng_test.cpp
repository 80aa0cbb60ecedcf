#include "bvhlab/geom/rng.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace bvhlab {
namespace {

// The reference outputs of Vigna's splitmix64.c for the seed 1234567, as published with it and
// used by other implementations' tests.
TEST(SplitMix64, ReproducesTheReferenceSequence) {
  SplitMix64 rng(1234567);
  for (const uint64_t want :
       {6457827717110365317ull, 3203168211198807973ull, 9817491932198370423ull,
        4593380528125082431ull, 16408922859458223821ull})
    EXPECT_EQ(rng.next(), want);
}

// Any output directly, as a scene needs to make one sphere alone: the same as calling next()
// that many times.
TEST(SplitMix64, AfterSkipsAheadExactly) {
  for (const uint64_t k : {0u, 1u, 2u, 3u, 1000u, 100000u}) {
    SplitMix64 walked(99);
    for (uint64_t i = 0; i < k; ++i) walked.next();
    SplitMix64 jumped = SplitMix64::after(99, k);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(jumped.next(), walked.next()) << k;
  }
}

// The top 24 bits over 2^24: exact in float, so in [0, 1) and never 1.
TEST(SplitMix64, FloatsAreTheTop24Bits) {
  SplitMix64 a(5), b(5);
  for (int i = 0; i < 1000; ++i) {
    const float f = a.next_float();
    EXPECT_EQ(double(f), double(b.next() >> 40) / 16777216.0);
    EXPECT_GE(f, 0.0f);
    EXPECT_LT(f, 1.0f);
  }
}

}  // namespace
}  // namespace bvhlab
