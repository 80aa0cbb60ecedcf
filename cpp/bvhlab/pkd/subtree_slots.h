#pragma once
// The slots of one heap subtree as one sequence, for the homework's quickselect
// (homework/partition.h): the left child's subtree level by level, then the subtree's root, then
// the right child's subtree. Selecting rank L = the left subtree's size puts the root's sphere at
// the root and the L below it in the left subtree, in place, with no copy: the slots themselves
// stay scattered over the heap, each level of a subtree one contiguous run.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <span>

#include "bvhlab/pkd/pkd_tree.h"

namespace bvhlab {

class SubtreeSlots {
 public:
  SubtreeSlots() = default;
  /* The subtree of heap node `root` in the tree `nodes`. */
  SubtreeSlots(std::span<PkdNode> nodes, uint64_t root)
      : nodes_(nodes.data()),
        root_(root),
        left_(pkd_subtree_size(2 * root + 1, nodes.size())),
        size_(pkd_subtree_size(root, nodes.size())) {}

  std::size_t size() const { return size_; }
  std::size_t left_size() const { return left_; }

  /* Slot k of the sequence. Within a child c's subtree, the k-th node in level order is at heap
     index c 2^j + k, j = floor(log2(k + 1)) its level. */
  PkdNode& operator[](std::size_t k) const { return nodes_[heap_index(k)]; }

  uint64_t heap_index(std::size_t k) const {
    if (k < left_) return in_child(2 * root_ + 1, k);
    if (k == left_) return root_;
    return in_child(2 * root_ + 2, k - left_ - 1);
  }

  class Iterator;
  /* For std::nth_element, quickselect's fallback. */
  Iterator begin() const;

 private:
  static uint64_t in_child(uint64_t child, uint64_t k) {
    const int level = int(std::bit_width(k + 1)) - 1;
    return (child << level) + k;
  }

  PkdNode* nodes_ = nullptr;
  uint64_t root_ = 0;
  std::size_t left_ = 0;
  std::size_t size_ = 0;
};

class SubtreeSlots::Iterator {
 public:
  using iterator_category = std::random_access_iterator_tag;
  using value_type = PkdNode;
  using difference_type = std::ptrdiff_t;
  using pointer = PkdNode*;
  using reference = PkdNode&;

  Iterator() = default;
  Iterator(const SubtreeSlots& slots, difference_type at) : slots_(slots), at_(at) {}

  reference operator*() const { return slots_[std::size_t(at_)]; }
  pointer operator->() const { return &**this; }
  reference operator[](difference_type d) const { return *(*this + d); }
  Iterator& operator++() { return ++at_, *this; }
  Iterator& operator--() { return --at_, *this; }
  Iterator operator++(int) { return {slots_, at_++}; }
  Iterator operator--(int) { return {slots_, at_--}; }
  Iterator& operator+=(difference_type d) { return at_ += d, *this; }
  Iterator& operator-=(difference_type d) { return at_ -= d, *this; }
  friend Iterator operator+(Iterator i, difference_type d) { return i += d; }
  friend Iterator operator+(difference_type d, Iterator i) { return i += d; }
  friend Iterator operator-(Iterator i, difference_type d) { return i -= d; }
  friend difference_type operator-(const Iterator& a, const Iterator& b) { return a.at_ - b.at_; }
  friend bool operator==(const Iterator& a, const Iterator& b) { return a.at_ == b.at_; }
  friend auto operator<=>(const Iterator& a, const Iterator& b) { return a.at_ <=> b.at_; }

 private:
  SubtreeSlots slots_;  // four words, copied: the iterator outlives the SubtreeSlots it came from
  difference_type at_ = 0;
};

inline SubtreeSlots::Iterator SubtreeSlots::begin() const {
  return {*this, 0};
}

static_assert(std::random_access_iterator<SubtreeSlots::Iterator>);

}  // namespace bvhlab
