#include "bvhlab/util/page_pool.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <new>

namespace bvhlab {

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

struct Block {
  void* start;
  std::size_t bytes;
  bool huge_pages;
};

/* The blocks handed out, by address, and the kept ones, oldest first. By default every kept byte
   was held by a live buffer since the last fresh mapping, which unmaps every kept block first:
   so the pool holds at most what the buffers held at once (plus the rounding to whole huge
   pages). */
class Pool {
 public:
  void* take(std::size_t bytes, bool huge_pages) {
    const std::size_t rounded =
        (std::max<std::size_t>(bytes, 1) + kHugePage - 1) / kHugePage * kHugePage;
    const std::scoped_lock lock(mutex_);
    auto best = kept_.end();
    for (auto it = kept_.begin(); it != kept_.end(); ++it)
      if (it->huge_pages == huge_pages && it->bytes >= rounded && it->bytes <= 2 * rounded &&
          (best == kept_.end() || it->bytes < best->bytes))
        best = it;
    if (best != kept_.end()) {
      const Block b = *best;
      kept_.erase(best);
      kept_bytes_ -= b.bytes;
      out_.emplace(b.start, b);
      return b.start;
    }
    trim_locked(kept_past_a_miss_);
    const Block b{map(rounded, huge_pages), rounded, huge_pages};
    out_.emplace(b.start, b);
    mapped_bytes_ += rounded;
    return b.start;
  }

  void give(void* start) noexcept {
    const std::scoped_lock lock(mutex_);
    const auto it = out_.find(start);
    if (it == out_.end()) return;
    kept_.push_back(it->second);
    kept_bytes_ += it->second.bytes;
    out_.erase(it);
    trim_locked(kPoolKeepsAtMost);
  }

  void keep_past_a_miss(std::size_t bytes) noexcept {
    const std::scoped_lock lock(mutex_);
    kept_past_a_miss_ = std::min(bytes, kPoolKeepsAtMost);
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
  /* Over-maps by a huge page and trims both ends, for a 2 MiB-aligned start. */
  static void* map(std::size_t bytes, bool huge_pages) {
    const std::size_t mapped = bytes + kHugePage;
    void* raw = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto at = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t start = (at + kHugePage - 1) / kHugePage * kHugePage;
    if (start > at) munmap(raw, start - at);
    if (const std::uintptr_t end = at + mapped; end > start + bytes)
      munmap(reinterpret_cast<void*>(start + bytes), end - start - bytes);
    madvise(reinterpret_cast<void*>(start), bytes, huge_pages ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
    return reinterpret_cast<void*>(start);
  }
  static void unmap(const Block& b) noexcept { munmap(b.start, b.bytes); }

  /* Unmaps kept blocks, oldest first, down to at most `bytes`. */
  void trim_locked(std::size_t bytes) noexcept {
    while (kept_bytes_ > bytes) {
      unmap(kept_.front());
      kept_bytes_ -= kept_.front().bytes;
      kept_.pop_front();
    }
  }

  std::mutex mutex_;
  std::map<void*, Block> out_;
  std::deque<Block> kept_;
  std::size_t kept_bytes_ = 0, mapped_bytes_ = 0, kept_past_a_miss_ = 0;
};

/* Never destroyed: a buffer in a static object may be freed after any static pool would be. */
Pool& pool() {
  static Pool& p = *new Pool;
  return p;
}

}  // namespace

void* take_pages(std::size_t bytes, bool huge_pages) {
  return pool().take(bytes, huge_pages);
}
void give_pages(void* block) noexcept {
  pool().give(block);
}
void release_kept_pages() noexcept {
  pool().release();
}
void keep_pages_past_a_miss(std::size_t bytes) noexcept {
  pool().keep_past_a_miss(bytes);
}
std::size_t kept_page_bytes() noexcept {
  return pool().kept_bytes();
}
std::size_t mapped_page_bytes() noexcept {
  return pool().mapped_bytes();
}

}  // namespace bvhlab
