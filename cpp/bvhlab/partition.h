#pragma once
// Partitioning: put the k smallest of a span first, the rest after, in expected linear time.
//
// The homework: "a recursive method based on a 'mean of three' approximation to the median, which
// runs in expected linear time", switching to insertion sort "when the chunk size got down to 8".

#include <algorithm>
#include <bit>
#include <cstddef>
#include <span>
#include <utility>

namespace bvhlab {

inline constexpr std::size_t kDefaultCutoff = 8;
inline constexpr std::size_t kMaxCutoff = 1024;

template <class T, class Less>
void insertion_sort(std::span<T> a, Less less) {
  for (std::size_t i = 1; i < a.size(); ++i) {
    T value = a[i];
    std::size_t j = i;
    for (; j > 0 && less(value, a[j - 1]); --j) a[j] = a[j - 1];
    a[j] = value;
  }
}

/* Quickselect with a median-of-three pivot and Hoare's partition (Hoare 1961, Sedgewick 1978),
   sorting subarrays of at most `cutoff` elements by insertion. Afterwards a[0, k) holds the k
   smallest. Equal keys stop both scans, so they split evenly instead of going quadratic; after
   2 log2 n rounds without finishing (an adversarial input) it hands over to std::nth_element,
   as introselect does (Musser 1997), so the worst case stays O(n log n). */
template <class T, class Less>
void quickselect(std::span<T> a, std::size_t k, std::size_t cutoff, Less less) {
  std::size_t lo = 0, hi = a.size();
  if (k == 0 || k >= hi) return;
  int rounds_left = 2 * int(std::bit_width(hi));
  while (hi - lo > cutoff) {
    if (rounds_left-- == 0) {
      std::nth_element(a.begin() + lo, a.begin() + k, a.begin() + hi, less);
      return;
    }
    const std::size_t mid = lo + (hi - lo) / 2;
    if (less(a[mid], a[lo])) std::swap(a[mid], a[lo]);
    if (less(a[hi - 1], a[mid])) {
      std::swap(a[hi - 1], a[mid]);
      if (less(a[mid], a[lo])) std::swap(a[mid], a[lo]);
    }
    const T pivot = a[mid];
    // a[lo] <= pivot <= a[hi - 1] bound both scans without index checks.
    std::size_t i = lo, j = hi - 1;
    for (;;) {
      do ++i; while (less(a[i], pivot));
      do --j; while (less(pivot, a[j]));
      if (i >= j) break;
      std::swap(a[i], a[j]);
    }
    // Now a[lo, j] <= pivot <= a[j + 1, hi), both parts non-empty.
    if (k == j + 1) return;
    if (k < j + 1) {
      hi = j + 1;
    } else {
      lo = j + 1;
    }
  }
  insertion_sort(a.subspan(lo, hi - lo), less);
}

}  // namespace bvhlab
