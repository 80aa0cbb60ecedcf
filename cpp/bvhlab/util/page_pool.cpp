#include "bvhlab/util/page_pool.h"

#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <mutex>
#include <new>

#ifndef MADV_POPULATE_WRITE  // a C library before glibc 2.35; the kernel's value
#define MADV_POPULATE_WRITE 23
#endif

namespace bvhlab {

namespace {

struct Block {
  void* start;
  std::size_t bytes;
  bool huge_pages, keepable;
};

/* The blocks handed out, by address, and the kept ones, oldest first, at most limit_ bytes of
   them: the most a process holds beyond what its buffers need. */
class Pool {
 public:
  void* take(std::size_t bytes, bool huge_pages, bool keepable) {
    const std::size_t rounded =
        (std::max<std::size_t>(bytes, 1) + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    const std::scoped_lock lock(mutex_);
    auto best = kept_.end();
    if (keepable)
      for (auto it = kept_.begin(); it != kept_.end(); ++it)
        if (it->huge_pages == huge_pages && it->bytes >= rounded && it->bytes <= 2 * rounded &&
            (best == kept_.end() || it->bytes < best->bytes))
          best = it;
    if (best != kept_.end()) {
      out_.emplace(best->start, *best);
      void* start = best->start;
      kept_bytes_ -= best->bytes;
      kept_.erase(best);
      return start;
    }
    const bool populate = can_keep(rounded, keepable);
    void* start = map(rounded, huge_pages, populate);
    if (start == nullptr) {
      trim_locked(0);
      start = map(rounded, huge_pages, populate);
      if (start == nullptr) throw std::bad_alloc();
    }
    try {
      out_.emplace(start, Block{start, rounded, huge_pages, keepable});
    } catch (...) {
      munmap(start, rounded);
      throw;
    }
    mapped_bytes_ += rounded;
    return start;
  }

  void give(void* start) noexcept {
    const std::scoped_lock lock(mutex_);
    const auto it = out_.find(start);
    if (it == out_.end()) {
      std::fputs("page pool: given a block it never handed out\n", stderr);
      std::abort();
    }
    const Block b = it->second;
    out_.erase(it);
    if (!can_keep(b.bytes, b.keepable)) {
      munmap(b.start, b.bytes);
      return;
    }
    try {
      kept_.push_back(b);
    } catch (...) {
      munmap(b.start, b.bytes);
      return;
    }
    kept_bytes_ += b.bytes;
    trim_locked(limit_);
  }

  void set_limit(std::size_t bytes) noexcept {
    const std::scoped_lock lock(mutex_);
    limit_ = std::min(bytes, kPoolKeepsAtMost);
    trim_locked(limit_);
  }
  std::size_t limit() noexcept {
    const std::scoped_lock lock(mutex_);
    return limit_;
  }
  void release() noexcept {
    const std::scoped_lock lock(mutex_);
    trim_locked(0);
  }
  std::size_t kept_bytes() noexcept {
    const std::scoped_lock lock(mutex_);
    return kept_bytes_;
  }
  std::size_t mapped_bytes() noexcept {
    const std::scoped_lock lock(mutex_);
    return mapped_bytes_;
  }

 private:
  bool can_keep(std::size_t bytes, bool keepable) const { return keepable && bytes <= limit_; }

  /* Over-maps by a huge page and trims both ends, for a 2 MiB-aligned start; null on failure.
     With `populate`, every page is faulted in at once, so a kept block is resident in whole: a
     buffer that touches more of it than the one before (a build on two threads writes a
     subtree's nodes in a room of their own) meets no fresh page, whose fault here costs
     milliseconds. */
  static void* map(std::size_t bytes, bool huge_pages, bool populate) {
    const std::size_t mapped = bytes + kHugePageBytes;
    void* raw = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) return nullptr;
    const auto at = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t start = (at + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    if (start > at) munmap(raw, start - at);
    if (const std::uintptr_t end = at + mapped; end > start + bytes)
      munmap(reinterpret_cast<void*>(start + bytes), end - start - bytes);
    void* block = reinterpret_cast<void*>(start);
    madvise(block, bytes, huge_pages ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
    // A kernel before 5.14 has no MADV_POPULATE_WRITE (EINVAL): its pages fault at first touch.
    if (populate && madvise(block, bytes, MADV_POPULATE_WRITE) != 0 && errno != EINVAL) {
      munmap(block, bytes);
      return nullptr;
    }
    return block;
  }

  /* Unmaps kept blocks, oldest first, down to at most `bytes`. */
  void trim_locked(std::size_t bytes) noexcept {
    while (kept_bytes_ > bytes) {
      munmap(kept_.front().start, kept_.front().bytes);
      kept_bytes_ -= kept_.front().bytes;
      kept_.pop_front();
    }
  }

  std::mutex mutex_;
  std::map<void*, Block> out_;
  std::deque<Block> kept_;
  std::size_t kept_bytes_ = 0, mapped_bytes_ = 0, limit_ = 0;
};

/* Never destroyed: a buffer in a static object may be freed after any static pool would be. */
Pool& pool() {
  static Pool& p = *new Pool;
  return p;
}

}  // namespace

void keep_freed_pages(std::size_t bytes) noexcept {
  pool().set_limit(bytes);
}
std::size_t freed_pages_kept_limit() noexcept {
  return pool().limit();
}
void* take_pages(std::size_t bytes, bool huge_pages, bool keepable) {
  return pool().take(bytes, huge_pages, keepable);
}
void give_pages(void* block) noexcept {
  pool().give(block);
}
void release_kept_pages() noexcept {
  pool().release();
}
std::size_t kept_page_bytes() noexcept {
  return pool().kept_bytes();
}
std::size_t mapped_page_bytes() noexcept {
  return pool().mapped_bytes();
}

}  // namespace bvhlab
