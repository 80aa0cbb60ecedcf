#pragma once
// The little parallelism bvhlab needs, with std::thread: a loop split in contiguous chunks, and
// two calls run side by side. Results never depend on the thread count.

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace bvhlab {

/* Calls fn(i) for i in [0, n), in `threads` contiguous chunks run concurrently. */
template <class Fn>
void parallel_for(std::size_t n, int threads, Fn&& fn) {
  const std::size_t chunks = std::clamp<std::size_t>(std::size_t(std::max(threads, 1)), 1,
                                                      std::max<std::size_t>(n / 4096, 1));
  const auto run = [&](std::size_t c) {
    for (std::size_t i = n * c / chunks, end = n * (c + 1) / chunks; i < end; ++i) fn(i);
  };
  std::vector<std::jthread> pool;
  for (std::size_t c = 1; c < chunks; ++c) pool.emplace_back(run, c);
  run(0);
}

/* a() on a new thread and b() on this one, if `parallel`; otherwise one after the other. */
template <class A, class B>
void maybe_in_parallel(bool parallel, A&& a, B&& b) {
  if (!parallel) {
    a();
    b();
    return;
  }
  std::jthread other(a);
  b();
}

}  // namespace bvhlab
