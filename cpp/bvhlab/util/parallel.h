#pragma once
// The little parallelism bvhlab needs, with std::thread: loops split in contiguous chunks or
// handed out an item at a time. Results never depend on the thread count.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace bvhlab {

/* Runs first() on a new thread and second() on this one, both to their end. An exception from
   either (a build's std::bad_alloc) reaches the caller, as it would from a call on one thread,
   rather than ending the process. */
template <class First, class Second>
void run_both(First&& first, Second&& second) {
  std::exception_ptr error;
  {
    std::jthread other([&] {
      try {
        first();
      } catch (...) {
        error = std::current_exception();
      }
    });
    second();
  }
  if (error) std::rethrow_exception(error);
}

/* Calls fn(begin, end, chunk) for the `chunks` contiguous chunks [n chunk / chunks, n (chunk + 1)
   / chunks) of [0, n) at once, a thread each, for passes whose chunks keep state of their own. */
template <class Fn>
void for_each_chunk(std::size_t n, std::size_t chunks, Fn&& fn) {
  const auto run = [&](std::size_t c) { fn(n * c / chunks, n * (c + 1) / chunks, c); };
  std::vector<std::jthread> pool;
  for (std::size_t c = 1; c < chunks; ++c) pool.emplace_back(run, c);
  run(0);
}

/* The chunks of a loop of n items on `threads` threads: a thread a chunk, none of fewer than
   4096 items, whose thread would cost more to start than they take. */
inline std::size_t chunks_for(std::size_t n, int threads) {
  return std::clamp<std::size_t>(std::size_t(std::max(threads, 1)), 1,
                                 std::max<std::size_t>(n / 4096, 1));
}

/* Calls fn(i) for i in [0, n), in `threads` contiguous chunks run concurrently. */
template <class Fn>
void parallel_for(std::size_t n, int threads, Fn&& fn) {
  for_each_chunk(n, chunks_for(n, threads), [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t i = begin; i < end; ++i) fn(i);
  });
}

/* part(begin, end) of the chunks_for(n, threads) contiguous chunks of [0, n) at once (one,
   part(0, 0), when n is 0), then merge(a, b) of the parts in chunk order from the first: the
   one-thread value part(0, n) when merge(part(a, b), part(b, c)) is part(a, c). */
template <class T, class Part, class Merge>
T parallel_reduce(std::size_t n, int threads, Part&& part, Merge&& merge) {
  std::vector<T> parts(chunks_for(n, threads));
  for_each_chunk(n, parts.size(), [&](std::size_t begin, std::size_t end, std::size_t chunk) {
    parts[chunk] = part(begin, end);
  });
  T all = parts[0];
  for (std::size_t c = 1; c < parts.size(); ++c) all = merge(all, parts[c]);
  return all;
}

/* Calls fn(i) for i in [0, n) on `threads` threads, each taking the next i when it is done with
   one: for items of uneven cost, like the rows of an image. */
template <class Fn>
void parallel_for_each(std::size_t n, int threads, Fn&& fn) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) fn(i);
  };
  std::vector<std::jthread> pool;
  for (std::size_t t = 1; t < std::min(std::size_t(std::max(threads, 1)), n); ++t)
    pool.emplace_back(worker);
  worker();
}

}  // namespace bvhlab
