#pragma once
// Building the P-k-d tree top down, as the homework builds its tree: the homework's quickselect
// leaves the left subtree's share of a subtree's spheres, the smallest on the node's axis, in the
// left subtree; the smallest of the others then goes to the node and the rest stay in the right
// subtree. The top levels are split in place over each subtree's scattered slots
// (subtree_slots.h); a subtree of at most 1/16 of the tree is copied out, built contiguously
// and written back to its heap slots. Beyond the nodes a thread holds that one copy, a byte a
// sphere, and the spheres can be made straight into the nodes: 10^9 spheres are 16 GB.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <stdexcept>
#include <string_view>

#include "bvhlab/geom/sphere.h"
#include "bvhlab/homework/partition.h"
#include "bvhlab/pkd/pkd_tree.h"
#include "bvhlab/util/parallel.h"
#include "bvhlab/util/progress.h"

namespace bvhlab {

struct PkdBuildConfig {
  PkdSplit split = PkdSplit::cycling;
  /* Quickselect sorts at most this many slots by insertion, as the homework's builder. */
  std::size_t cutoff = kDefaultCutoff;
  /* Threads to build with (the two subtrees of a node are built at once); the tree is the same
     for any count. */
  int threads = 1;
};

/* Told, from any thread, each of 10, 20, ..., 100 percent of a stage's work as it is done: the
   spheres made ("making the spheres", make_pkd_tree) and the build ("building"). */
using PkdProgress = std::function<void(std::string_view stage, int percent)>;

/* The P-k-d builders, by name: the homework's cycling axes first. */
struct PkdBuilderInfo {
  std::string_view name;
  std::string_view description;
  PkdSplit split;
};
std::span<const PkdBuilderInfo> pkd_builders();
/* The builder with this name, or nullptr. */
const PkdBuilderInfo* find_pkd_builder(std::string_view name);

/* Rearranges `nodes`, in any order, into the P-k-d tree; a longest split writes each node's axis
   into its word. */
void build_pkd(std::span<PkdNode> nodes, const PkdBuildConfig& config,
               const PkdProgress& progress = {});

/* The build's work, by which it tells its progress: the slots each split partitions, summed,
   which is each slot once for every subtree with children that holds it. */
uint64_t pkd_build_work(uint64_t n);

/* The tree over n spheres, sphere(i) making sphere i, from any of config.threads threads: node i
   is made from sphere i (its centre and id; no array of spheres is held), then the tree is
   built; where the radii differ, they are made again in node order, with each top subtree's
   largest. Throws std::length_error beyond PkdNode::kMaxSpheres spheres. */
template <class MakeSphere>
PkdTree make_pkd_tree(uint64_t n, MakeSphere&& sphere, const PkdBuildConfig& config = {},
                      const PkdProgress& progress = {});

/* The tree over `spheres`, as above. */
PkdTree make_pkd_tree(std::span<const Sphere> spheres, const PkdBuildConfig& config = {});

namespace pkd_detail {

/* Each subtree's largest radius, for the top kPkdBoundNodes subtrees. */
void bound_subtree_radii(PkdTree& tree);

}  // namespace pkd_detail

template <class MakeSphere>
PkdTree make_pkd_tree(uint64_t n, MakeSphere&& sphere, const PkdBuildConfig& config,
                      const PkdProgress& progress) {
  if (n > PkdNode::kMaxSpheres) throw std::length_error("a P-k-d tree holds at most 2^30 spheres");
  PkdTree tree;
  tree.split = config.split;
  tree.nodes.resize(n);
  const Sphere first = n > 0 ? sphere(uint64_t{0}) : Sphere{};
  bool same = true;
  std::mutex merging;
  Progress made(n, progress ? 10 : 0,
                [&](int percent) { progress("making the spheres", percent); });
  tree.bounds = Aabb::empty();
  float largest = 0.0f;
  std::span<PkdNode> nodes = tree.nodes;
  // In blocks handed out as the threads finish one, so that progress can be told; the box, the
  // largest radius and whether the radii are all the same are merged a block at a time.
  constexpr uint64_t kBlock = uint64_t{1} << 20;
  const uint64_t blocks = (n + kBlock - 1) / kBlock;
  parallel_for_each(blocks, config.threads, [&](std::size_t b) {
    Aabb box = Aabb::empty();
    float block_largest = 0.0f;
    bool block_same = true;
    const uint64_t begin = b * kBlock, end = std::min(n, begin + kBlock);
    for (uint64_t i = begin; i < end; ++i) {
      const Sphere s = sphere(i);
      nodes[i] = {s.center, uint32_t(i)};
      box = merge(box, bounds(s));
      block_largest = std::max(block_largest, s.radius);
      block_same = block_same && s.radius == first.radius;
    }
    {
      const std::lock_guard lock(merging);
      tree.bounds = merge(tree.bounds, box);
      largest = std::max(largest, block_largest);
      same = same && block_same;
    }
    made.add(end - begin);
  });
  tree.radius = largest;
  build_pkd(tree.nodes, config, progress);
  if (!same) {
    tree.radii.resize(n);
    std::span<float> radii = tree.radii;
    parallel_for(n, config.threads,
                 [&](std::size_t i) { radii[i] = sphere(nodes[i].id()).radius; });
    pkd_detail::bound_subtree_radii(tree);
  }
  return tree;
}

}  // namespace bvhlab
