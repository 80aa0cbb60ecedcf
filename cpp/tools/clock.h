#pragma once
// The tool's one clock: the steady clock, read as seconds since a start.

#include <chrono>

namespace bvhlab::cli {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace bvhlab::cli
