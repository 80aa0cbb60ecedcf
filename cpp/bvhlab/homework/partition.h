#pragma once
// Partitioning: put the k smallest of a span first, the rest after, in expected linear time.
//
// The homework: "a recursive method based on a 'mean of three' approximation to the median, which
// runs in expected linear time", switching to insertion sort "when the chunk size got down to 8".
// Each function takes a span, or any sequence of the same shape (size(), operator[] giving a
// reference, begin() giving a random-access iterator): the P-k-d tree's build partitions a
// subtree whose slots are scattered over the heap (pkd/subtree_slots.h).

#include <algorithm>
#include <bit>
#include <concepts>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace bvhlab {

inline constexpr std::size_t kDefaultCutoff = 8;
inline constexpr std::size_t kMaxCutoff = 1024;

template <class Seq>
using ElementOf = std::remove_cvref_t<decltype(std::declval<Seq&>()[0])>;

/* A view of slots, copied by value like a span: a container here would be partitioned as a copy. */
template <class Seq>
concept SlotView = std::is_trivially_copyable_v<Seq> && requires(const Seq& a, std::size_t i) {
  { a.size() } -> std::convertible_to<std::size_t>;
  { a[i] } -> std::same_as<ElementOf<Seq>&>;
};

/* Sorts a[lo, hi). */
template <SlotView Seq, class Less>
void insertion_sort(Seq& a, std::size_t lo, std::size_t hi, Less less) {
  for (std::size_t i = lo + 1; i < hi; ++i) {
    ElementOf<Seq> value = a[i];
    std::size_t j = i;
    for (; j > lo && less(value, a[j - 1]); --j) a[j] = a[j - 1];
    a[j] = value;
  }
}

template <SlotView Seq, class Less>
void insertion_sort(Seq a, Less less) {
  insertion_sort(a, 0, a.size(), less);
}

/* Hoare's partition of a[lo, hi) around `pivot`, given a[lo] <= pivot <= a[hi - 1]. Returns j
   with a[lo, j] <= pivot <= a[j + 1, hi), both parts non-empty. Blocks of elements are scanned
   first without branches, recording which are on the wrong side, and those are then swapped in
   pairs (Edelkamp and Weiss, "BlockQuicksort", ESA 2016): on random keys every comparison is a
   coin toss, which a branch predictor cannot learn. The last few elements go through the
   classic scan, whose sentinels are a[l - 1] <= pivot and a[r] >= pivot. */
template <SlotView Seq, class Less>
std::size_t hoare_partition(Seq& a, std::size_t lo, std::size_t hi, const ElementOf<Seq>& pivot,
                            Less less) {
  constexpr std::size_t kBlock = 64;
  unsigned char left_off[kBlock], right_off[kBlock];
  std::size_t l = lo + 1, r = hi - 1;  // a[l, r) is still to be looked at
  std::size_t left_n = 0, right_n = 0, left_at = 0, right_at = 0;
  while (r - l >= 2 * kBlock) {
    if (left_n == 0) {
      left_at = 0;
      for (std::size_t i = 0; i < kBlock; ++i) {
        left_off[left_n] = (unsigned char)i;
        left_n += !less(a[l + i], pivot);
      }
    }
    if (right_n == 0) {
      right_at = 0;
      for (std::size_t i = 0; i < kBlock; ++i) {
        right_off[right_n] = (unsigned char)i;
        right_n += !less(pivot, a[r - 1 - i]);
      }
    }
    const std::size_t pairs = std::min(left_n, right_n);
    for (std::size_t k = 0; k < pairs; ++k)
      std::swap(a[l + left_off[left_at + k]], a[r - 1 - right_off[right_at + k]]);
    left_n -= pairs, right_n -= pairs, left_at += pairs, right_at += pairs;
    if (left_n == 0) l += kBlock;
    if (right_n == 0) r -= kBlock;
  }
  std::size_t i = l - 1, j = r;
  for (;;) {
    do ++i;
    while (less(a[i], pivot));
    do --j;
    while (less(pivot, a[j]));
    if (i >= j) return j;
    std::swap(a[i], a[j]);
  }
}

/* Quickselect with a median-of-three pivot (Hoare 1961, Sedgewick 1978), sorting subarrays of at
   most `cutoff` elements by insertion. Afterwards a[0, k) holds the k smallest. Equal keys stop
   both scans, so they split evenly instead of going quadratic; after 2 log2 n rounds without
   finishing (an adversarial input) it hands over to std::nth_element, as introselect does
   (Musser 1997), so the worst case stays O(n log n). */
template <SlotView Seq, class Less>
void quickselect(Seq a, std::size_t k, std::size_t cutoff, Less less) {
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
    const ElementOf<Seq> pivot = a[mid];
    const std::size_t j = hoare_partition(a, lo, hi, pivot, less);
    if (k == j + 1) return;
    if (k < j + 1) {
      hi = j + 1;
    } else {
      lo = j + 1;
    }
  }
  insertion_sort(a, lo, hi, less);
}

}  // namespace bvhlab
