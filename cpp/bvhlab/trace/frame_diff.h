#pragma once
// Two frames compared pixel by pixel: the check an image must pass before its variant is timed.
// A checksum and a hit count cannot serve: two pixels' hits swapped keep both.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bvhlab/geom/hit.h"
#include "bvhlab/trace/trace.h"

namespace bvhlab {

/* How far a hit may be from the expected one and still agree with it. The default is bit for
   bit, which every bvhlab traversal promises (the same float arithmetic as the reference);
   another library's own sphere test rounds otherwise, so its t may be given a relative band. */
struct HitTolerance {
  /* |got.t - expected.t| <= max(t_relative * |expected.t|, t_absolute): the floor is for short
     rays (secondary ones), whose t a relative band would hold to a few ulps. */
  double t_relative = 0;
  double t_absolute = 0;
};

/* The same sphere, or both a miss (whose t means nothing), with t within `tolerance`. The leaf
   is not compared: another tree holds the same sphere in another leaf. */
bool hits_agree(const Hit& expected, const Hit& got, HitTolerance tolerance = {});

/* One pixel whose hit disagrees with the expected one. */
struct PixelDiff {
  int x = 0;
  int y = 0; /* from the top, as Frame's rows */
  Hit expected;
  Hit got;
};

/* Where two frames disagree. */
struct FrameDiff {
  bool same_size = true;     /* if not, no pixel was compared and every one counts */
  int width = 0, height = 0; /* the expected frame's */
  int got_width = 0, got_height = 0;
  uint64_t pixels = 0; /* the expected frame's */
  uint64_t differing = 0;
  std::vector<PixelDiff> first; /* the first differing pixels, row by row */

  bool same() const { return same_size && differing == 0; }
  /* The share of the expected frame's pixels that agree: 0 for frames of two sizes, 1 for two
     empty frames. */
  double agreement() const;
  /* One line, no newline: how many pixels differ and the first of them, each as
     (x, y) expected <sphere> t=<t> got <sphere> t=<t>; or the two sizes. */
  std::string summary() const;
};

/* Compares every pixel of `got` with `expected`, keeping the first `keep` that disagree. */
FrameDiff diff_frames(const Frame& expected, const Frame& got, HitTolerance tolerance = {},
                      std::size_t keep = 4);

}  // namespace bvhlab
