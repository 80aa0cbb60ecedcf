#include "bvhlab/bvh/sorted_refs.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace bvhlab {
namespace {

float centroid2(const PrimRef& r, int axis) {
  return lane(r.centroid2(), axis + 1);
}

// Three kinds of box, by index: on a coarse grid, so that many centroids are equal, negative ones
// too; points at -0 and +0 on every axis (equal keys); and centroids anywhere in [1, 2), whose
// keys share their high byte, so that a radix pass is skipped, and differ in the low ones.
std::vector<Aabb> mixed_boxes(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cell(-20, 20);
  std::uniform_real_distribution<float> unit(1.0f, 2.0f);
  std::vector<Aabb> boxes(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 3 == 0) {
      const Vec3 c{cell(rng) * 0.5f, cell(rng) * 0.5f, cell(rng) * 0.5f};
      boxes[i] = {c - Vec3{0.25f, 0.25f, 0.25f}, c + Vec3{0.25f, 0.25f, 0.25f}};
    } else if (i % 3 == 1) {
      const float z = (i / 3) % 2 == 0 ? -0.0f : 0.0f;
      boxes[i] = {{z, z, z}, {z, z, z}};
    } else {
      const Vec3 c{unit(rng), unit(rng), unit(rng)};
      boxes[i] = {c, c};
    }
  }
  return boxes;
}

// Both sorts order by centroid (-0 equal to +0), ties in their input's order, so from the boxes'
// order they agree reference for reference: on 2^16 boxes, on small runs, on none, and on a run of
// the [1, 2) kind alone, where the sort of a run skips its top pass.
TEST(SortedRefs, BothSortsOrderByCentroidTiesInInputOrder) {
  std::vector<std::vector<Aabb>> inputs;
  for (const std::size_t n :
       {std::size_t{0}, std::size_t{1}, std::size_t{300}, std::size_t{1} << 16})
    inputs.push_back(mixed_boxes(n));
  std::vector<Aabb> unit;
  for (std::size_t i = 2; i < inputs.back().size(); i += 3) unit.push_back(inputs.back()[i]);
  inputs.push_back(unit);
  for (const std::vector<Aabb>& boxes : inputs) {
    const std::size_t n = boxes.size();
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
