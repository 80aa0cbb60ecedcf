#include "bvhlab/bvh/sorted_refs.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace bvhlab {
namespace {

float centroid2(const PrimRef& r, int axis) {
  return lane(r.centroid2(), axis + 1);
}

// Boxes on a coarse grid, so that many centroids are equal, with -0 and negative coordinates.
std::vector<Aabb> grid_boxes(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cell(-20, 20);
  std::vector<Aabb> boxes(n);
  for (Aabb& b : boxes) {
    const Vec3 c{cell(rng) * 0.5f, cell(rng) * 0.5f, cell(rng) == 0 ? -0.0f : cell(rng) * 0.5f};
    b = {c - Vec3{0.25f, 0.25f, 0.25f}, c + Vec3{0.25f, 0.25f, 0.25f}};
  }
  return boxes;
}

// Both sorts order by centroid, ties in their input's order, so from the boxes' order they agree
// reference for reference; across a digit of every radix pass (2^16 boxes), on small runs, and on
// none.
TEST(SortedRefs, BothSortsOrderByCentroidTiesInInputOrder) {
  for (const std::size_t n :
       {std::size_t{0}, std::size_t{1}, std::size_t{300}, std::size_t{1} << 16}) {
    const std::vector<Aabb> boxes = grid_boxes(n);
    std::vector<PrimRef> refs(n);
    for (std::size_t i = 0; i < n; ++i) refs[i] = PrimRef(boxes[i], uint32_t(i));
    Buffer<uint64_t> a(n), b(n);
    for (int axis = 0; axis < 3; ++axis) {
      const Buffer<PrimRef> whole = sorted_by(boxes, axis, a, b, 2);
      std::vector<PrimRef> run(n);
      sort_refs(refs, axis, run);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(whole[i].id(), run[i].id()) << n << " axis " << axis << " at " << i;
        if (i == 0) continue;
        const float before = centroid2(run[i - 1], axis), here = centroid2(run[i], axis);
        ASSERT_TRUE(before < here || (before == here && run[i - 1].id() < run[i].id()))
            << n << " axis " << axis << " at " << i;
      }
    }
  }
}

}  // namespace
}  // namespace bvhlab
