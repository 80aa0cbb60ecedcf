#include "bvhlab/pkd/build.h"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <thread>
#include <utility>

#include "bvhlab/pkd/subtree_slots.h"

namespace bvhlab {

namespace {

template <int axis>
struct ByCenter {
  bool operator()(const PkdNode& a, const PkdNode& b) const {
    return a.center[axis] < b.center[axis];
  }
};

/* Leaves the root's sphere at the subtree's root and the left subtree's below it on `axis`:
   quickselect puts the left_size() smallest first, and the smallest of the rest is then swapped
   to the root, one slot after them. */
template <int axis>
void split_subtree(const SubtreeSlots& slots, std::size_t cutoff) {
  const std::size_t k = slots.left_size();
  quickselect(slots, k, cutoff, ByCenter<axis>{});
  std::size_t smallest = k;
  for (std::size_t i = k + 1; i < slots.size(); ++i)
    if (ByCenter<axis>{}(slots[i], slots[smallest])) smallest = i;
  std::swap(slots[k], slots[smallest]);
}

void split_on(int axis, const SubtreeSlots& slots, std::size_t cutoff) {
  switch (axis) {
    case 0:
      return split_subtree<0>(slots, cutoff);
    case 1:
      return split_subtree<1>(slots, cutoff);
    default:
      return split_subtree<2>(slots, cutoff);
  }
}

/* The axis along which the subtree's centres spread the most; the lowest on a tie. */
int longest_axis(const SubtreeSlots& slots) {
  Aabb centres = Aabb::empty();
  for (std::size_t k = 0; k < slots.size(); ++k)
    centres = merge(centres, {slots[k].center, slots[k].center});
  return centres.longest_axis();
}

void build_subtree(std::span<PkdNode> nodes, uint64_t root, const PkdBuildConfig& config,
                   int threads) {
  if (2 * root + 1 >= nodes.size()) return;  // a leaf: nothing below it to split
  const SubtreeSlots slots(nodes, root);
  const int axis = config.split == PkdSplit::cycling ? pkd_depth(root) % 3 : longest_axis(slots);
  split_on(axis, slots, config.cutoff);
  if (config.split == PkdSplit::longest)
    nodes[root].word = nodes[root].id() | uint32_t(axis) << PkdNode::kIdBits;
  if (threads > 1) {
    std::jthread left(build_subtree, nodes, 2 * root + 1, std::cref(config), threads / 2);
    build_subtree(nodes, 2 * root + 2, config, threads - threads / 2);
  } else {
    build_subtree(nodes, 2 * root + 1, config, 1);
    build_subtree(nodes, 2 * root + 2, config, 1);
  }
}

}  // namespace

void build_pkd(std::span<PkdNode> nodes, const PkdBuildConfig& config) {
  build_subtree(nodes, 0, config, std::max(config.threads, 1));
}

PkdTree make_pkd_tree(std::span<const Sphere> spheres, const PkdBuildConfig& config) {
  if (spheres.size() > PkdNode::kMaxSpheres)
    throw std::length_error("a P-k-d tree holds at most 2^30 spheres");
  PkdTree tree;
  tree.split = config.split;
  tree.nodes.resize(spheres.size());
  float largest = 0.0f;
  bool same = true;
  tree.bounds = Aabb::empty();
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    tree.nodes[i] = {spheres[i].center, uint32_t(i)};
    largest = std::max(largest, spheres[i].radius);
    same = same && spheres[i].radius == spheres[0].radius;
    tree.bounds = merge(tree.bounds, bounds(spheres[i]));
  }
  tree.radius = largest;
  build_pkd(tree.nodes, config);
  if (!same) {
    const std::size_t n = spheres.size();
    tree.radii.resize(n);
    for (std::size_t i = 0; i < n; ++i) tree.radii[i] = spheres[tree.nodes[i].id()].radius;
    Buffer<float> below(tree.radii.begin(), tree.radii.end());  // each subtree's largest
    for (std::size_t i = n; i-- > 1;) below[(i - 1) / 2] = std::max(below[(i - 1) / 2], below[i]);
    tree.subtree_radius.assign(
        below.begin(), below.begin() + std::ptrdiff_t(std::min<uint64_t>(n, kPkdBoundNodes)));
  }
  return tree;
}

}  // namespace bvhlab
