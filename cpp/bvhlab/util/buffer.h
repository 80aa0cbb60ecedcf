#pragma once
// Buffer<T>: a vector for the large arrays (spheres, nodes). Its elements are default-initialised,
// so the first write, not the allocation, touches each page. Arrays of 2 MiB or more take their
// pages from the page pool (page_pool.h), offered to the kernel for transparent huge pages
// (first-touch faults cut 512-fold), and kept when freed where the process keeps freed pages;
// such a process has each block faulted in whole when the pool maps it.
// FreshBuffer<T> always takes fresh pages from the kernel, and SmallPageBuffer<T> fresh 4 KiB
// pages: to measure what first touches and huge pages cost.

#include <cstddef>
#include <new>
#include <utility>
#include <vector>

#include "bvhlab/util/page_pool.h"

namespace bvhlab {

template <class T, bool HugePages = true, bool Keepable = true>
struct PageAllocator {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = PageAllocator<U, HugePages, Keepable>;
  };

  PageAllocator() = default;
  template <class U>
  PageAllocator(const PageAllocator<U, HugePages, Keepable>&) {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePageBytes) return static_cast<T*>(::operator new(bytes));
    return static_cast<T*>(take_pages(bytes, HugePages, Keepable));
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < kHugePageBytes) {
      ::operator delete(p);
    } else {
      give_pages(p);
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
using Buffer = std::vector<T, PageAllocator<T, true, true>>;
template <class T>
using FreshBuffer = std::vector<T, PageAllocator<T, true, false>>;
template <class T>
using SmallPageBuffer = std::vector<T, PageAllocator<T, false, false>>;

}  // namespace bvhlab
