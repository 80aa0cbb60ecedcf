#pragma once
// Buffer<T>: a vector for the large arrays (spheres, nodes). Its elements are default-initialised,
// so the first write, not the allocation, touches each page, and its memory is offered to the
// kernel for transparent huge pages, which cut first-touch page faults 512-fold.
// SmallPageBuffer<T> is the same with ordinary 4 KiB pages, to measure what huge pages save.

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace bvhlab {

template <class T, bool HugePages = true>
struct PageAllocator {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = PageAllocator<U, HugePages>;
  };
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  PageAllocator() = default;
  template <class U>
  PageAllocator(const PageAllocator<U, HugePages>&) {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (p == nullptr) throw std::bad_alloc();
    madvise(p, rounded, HugePages ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < kHugePage) {
      ::operator delete(p);
    } else {
      std::free(p);
    }
  }
  /* Default-initialise: no zeroing pass that would fault every page in before its real use. */
  template <class U>
  void construct(U* p) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  friend bool operator==(const PageAllocator&, const PageAllocator&) { return true; }
};

template <class T>
using Buffer = std::vector<T, PageAllocator<T, true>>;
template <class T>
using SmallPageBuffer = std::vector<T, PageAllocator<T, false>>;

}  // namespace bvhlab
