#pragma once
// The spheres a trace's hits name by Hit::leaf. Most structures keep them as an array in their
// own order; the P-k-d tree keeps only its nodes (centre and id) and its radii, and makes each
// sphere from its node when asked, so that 10^9 spheres are never held twice.

#include <cstddef>
#include <span>
#include <type_traits>

#include "bvhlab/geom/sphere.h"
#include "bvhlab/pkd/pkd_tree.h"

namespace bvhlab {

class LeafSpheres {
 public:
  LeafSpheres(std::span<const Sphere> spheres) : spheres_(spheres), size_(spheres.size()) {}
  template <class Range>
  requires std::is_convertible_v<const Range&, std::span<const Sphere>> LeafSpheres(
      const Range& spheres)
      : LeafSpheres(std::span<const Sphere>(spheres)) {}
  explicit LeafSpheres(const PkdView& tree)
      : pkd_(tree), from_pkd_(true), size_(tree.nodes.size()) {}

  std::size_t size() const { return size_; }
  Sphere operator[](std::size_t leaf) const {
    return from_pkd_ ? Sphere{pkd_.nodes[leaf].center, pkd_.radius_of(leaf)} : spheres_[leaf];
  }

 private:
  std::span<const Sphere> spheres_;
  PkdView pkd_;
  bool from_pkd_ = false;
  std::size_t size_;
};

}  // namespace bvhlab
