#include "bvhlab/trace/frame_diff.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>

namespace bvhlab {

namespace {

/* A hit as the summary names it: the sphere and its t to the last bit (9 digits round-trip a
   float), or a miss. */
std::string hit_text(const Hit& h) {
  if (h.prim == kNoHit) return "miss";
  char buf[64];
  std::snprintf(buf, sizeof buf, "sphere %u t=%.9g", h.prim, double(h.t));
  return buf;
}

std::string size_text(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

bool hits_agree(const Hit& expected, const Hit& got, HitTolerance tolerance) {
  if (expected.prim != got.prim) return false;
  if (expected.prim == kNoHit) return true;
  if (std::bit_cast<uint32_t>(expected.t) == std::bit_cast<uint32_t>(got.t)) return true;
  const double band =
      std::max(tolerance.t_relative * std::abs(double(expected.t)), tolerance.t_absolute);
  return band > 0 && std::abs(double(got.t) - double(expected.t)) <= band;
}

double FrameDiff::agreement() const {
  if (!same_size) return 0.0;
  return pixels == 0 ? 1.0 : double(pixels - differing) / double(pixels);
}

std::string FrameDiff::summary() const {
  if (!same_size)
    return "a " + size_text(got_width, got_height) + " frame where " + size_text(width, height) +
           " was expected";
  std::string out = std::to_string(differing) + " of " + std::to_string(pixels) + " pixels differ";
  for (std::size_t i = 0; i < first.size(); ++i) {
    const PixelDiff& d = first[i];
    out += (i == 0 ? ": (" : ", (") + std::to_string(d.x) + ", " + std::to_string(d.y) +
           ") expected " + hit_text(d.expected) + " got " + hit_text(d.got);
  }
  if (differing > first.size()) out += ", ...";
  return out;
}

FrameDiff diff_frames(const Frame& expected, const Frame& got, HitTolerance tolerance,
                      std::size_t keep) {
  FrameDiff diff;
  diff.width = expected.width;
  diff.height = expected.height;
  diff.got_width = got.width;
  diff.got_height = got.height;
  diff.pixels = expected.hits.size();
  diff.same_size = expected.width == got.width && expected.height == got.height &&
                   expected.hits.size() == got.hits.size();
  if (!diff.same_size) {
    diff.differing = diff.pixels;
    return diff;
  }
  for (std::size_t i = 0; i < expected.hits.size(); ++i) {
    if (hits_agree(expected.hits[i], got.hits[i], tolerance)) continue;
    if (diff.first.size() < keep) {
      const std::size_t w = std::size_t(expected.width > 0 ? expected.width : 1);
      diff.first.push_back({int(i % w), int(i / w), expected.hits[i], got.hits[i]});
    }
    ++diff.differing;
  }
  return diff;
}

}  // namespace bvhlab
