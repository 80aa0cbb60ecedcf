#include "bvhlab/pkd/build.h"

#include <algorithm>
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

/* Leaves the k smallest of `slots` on `axis` first and the smallest of the rest after them, at
   k: quickselect puts the k smallest first, then the rest are scanned for theirs. */
template <int axis, class Slots>
void split_at(Slots slots, std::size_t k, std::size_t cutoff) {
  quickselect(slots, k, cutoff, ByCenter<axis>{});
  std::size_t smallest = k;
  for (std::size_t i = k + 1; i < slots.size(); ++i)
    if (ByCenter<axis>{}(slots[i], slots[smallest])) smallest = i;
  std::swap(slots[k], slots[smallest]);
}

template <class Slots>
void split_on(int axis, Slots slots, std::size_t k, std::size_t cutoff) {
  switch (axis) {
    case 0:
      return split_at<0>(slots, k, cutoff);
    case 1:
      return split_at<1>(slots, k, cutoff);
    default:
      return split_at<2>(slots, k, cutoff);
  }
}

/* The axis along which the centres spread the most; the lowest on a tie. */
template <class Slots>
int longest_axis(const Slots& slots) {
  Aabb centres = Aabb::empty();
  for (std::size_t k = 0; k < slots.size(); ++k)
    centres = merge(centres, {slots[k].center, slots[k].center});
  return centres.longest_axis();
}

/* Splits `slots`, a subtree's in the order [left subtree, root, right subtree], at their root
   (rank `left`) on the axis of a node at `depth`, which it stores in a longest split. Returns
   the work, the slots split. */
template <class Slots>
std::size_t split_subtree(Slots slots, std::size_t left, int depth, const PkdBuildConfig& config) {
  const bool cycling = config.split == PkdSplit::cycling;
  const int axis = cycling ? depth % 3 : longest_axis(slots);
  split_on(axis, slots, left, config.cutoff);
  if (!cycling) slots[left].word = slots[left].id() | uint32_t(axis) << PkdNode::kIdBits;
  return slots.size();
}

/* Subtrees at least this large report their own split's work as soon as it is done; smaller
   ones add theirs up and hand it to the first large ancestor. */
constexpr std::size_t kProgressGrain = std::size_t{1} << 16;

/* Reports a subtree's split, and its children's work when they are done, if it is large;
   returns what is left for its ancestor to report. */
class Reported {
 public:
  Reported(Progress& progress, std::size_t work) : progress_(progress), work_(work) {
    if (large()) progress_.add(work_);
  }
  uint64_t done(uint64_t below) {
    if (!large()) return work_ + below;
    progress_.add(below);
    return 0;
  }

 private:
  bool large() const { return work_ >= kProgressGrain; }
  Progress& progress_;
  std::size_t work_;
};

/* Builds a subtree held contiguously as [left subtree, root, right subtree], each part the same
   below: quickselect then scans memory in order, and the deeper levels stay in cache. `depth` is
   its root's in the whole tree. Returns the work not yet reported. */
uint64_t build_in_order(std::span<PkdNode> slots, int depth, const PkdBuildConfig& config,
                        Progress& progress) {
  if (slots.size() < 2) return 0;
  const std::size_t left = pkd_subtree_size(1, slots.size());
  Reported reported(progress, split_subtree(slots, left, depth, config));
  return reported.done(build_in_order(slots.first(left), depth + 1, config, progress) +
                       build_in_order(slots.subspan(left + 1), depth + 1, config, progress));
}

/* Copies heap node `root`'s subtree into `out`, a level (one run of the heap) at a time. */
void gather(std::span<const PkdNode> nodes, uint64_t root, std::span<PkdNode> out) {
  std::size_t at = 0;
  for (uint64_t first = root, width = 1; first < nodes.size(); first = 2 * first + 1, width *= 2) {
    const uint64_t count = std::min<uint64_t>(width, nodes.size() - first);
    std::copy_n(nodes.begin() + std::ptrdiff_t(first), count, out.begin() + std::ptrdiff_t(at));
    at += count;
  }
}

/* Writes a subtree built in order to its slots under heap node `root`: the same shape, as a
   subtree of a left-balanced tree is itself left-balanced. */
void scatter(std::span<const PkdNode> in_order, std::span<PkdNode> nodes, uint64_t root) {
  if (in_order.empty()) return;
  const std::size_t left = pkd_subtree_size(1, in_order.size());
  nodes[root] = in_order[left];
  scatter(in_order.first(left), nodes, 2 * root + 1);
  scatter(in_order.subspan(left + 1), nodes, 2 * root + 2);
}

/* Builds heap node `root`'s subtree on one thread: in a contiguous copy once it fits `scratch`,
   above that in place, over its scattered slots. Returns the work not yet reported. */
uint64_t build_alone(std::span<PkdNode> nodes, uint64_t root, const PkdBuildConfig& config,
                     std::span<PkdNode> scratch, Progress& progress) {
  const uint64_t size = pkd_subtree_size(root, nodes.size());
  if (size < 2) return 0;
  if (size <= scratch.size()) {
    const std::span<PkdNode> copy = scratch.first(size);
    gather(nodes, root, copy);
    const uint64_t work = build_in_order(copy, pkd_depth(root), config, progress);
    scatter(copy, nodes, root);
    return work;
  }
  const SubtreeSlots slots(nodes, root);
  Reported reported(progress, split_subtree(slots, slots.left_size(), pkd_depth(root), config));
  return reported.done(build_alone(nodes, 2 * root + 1, config, scratch, progress) +
                       build_alone(nodes, 2 * root + 2, config, scratch, progress));
}

/* The largest subtree a thread copies: 1/16 of the tree, a byte a sphere for each thread, so
   that the top four levels or so are split in place. */
uint64_t copy_capacity(uint64_t n) {
  return std::min(n, std::max<uint64_t>(n / 16, 4096));
}

/* Builds heap node `root`'s subtree on `threads` threads, the two children's at once. Returns
   the work not yet reported. */
uint64_t build_subtree(std::span<PkdNode> nodes, uint64_t root, const PkdBuildConfig& config,
                       int threads, Progress& progress) {
  const uint64_t size = pkd_subtree_size(root, nodes.size());
  const uint64_t capacity = copy_capacity(nodes.size());
  if (threads == 1 || size <= capacity) {
    Buffer<PkdNode> scratch(std::min(size, capacity));
    return build_alone(nodes, root, config, scratch, progress);
  }
  const SubtreeSlots slots(nodes, root);
  Reported reported(progress, split_subtree(slots, slots.left_size(), pkd_depth(root), config));
  uint64_t left_work = 0, right_work = 0;
  run_both([&] { left_work = build_subtree(nodes, 2 * root + 1, config, threads / 2, progress); },
           [&] {
             right_work =
                 build_subtree(nodes, 2 * root + 2, config, threads - threads / 2, progress);
           });
  return reported.done(left_work + right_work);
}

}  // namespace

std::span<const PkdBuilderInfo> pkd_builders() {
  static constexpr PkdBuilderInfo kBuilders[] = {
      {"pkd", "P-k-d tree: the spheres as nodes, median splits, axes cycling x, y, z",
       PkdSplit::cycling},
      {"pkd_longest", "P-k-d tree, each split across its subtree's longest extent",
       PkdSplit::longest},
  };
  return kBuilders;
}

const PkdBuilderInfo* find_pkd_builder(std::string_view name) {
  for (const PkdBuilderInfo& b : pkd_builders())
    if (b.name == name) return &b;
  return nullptr;
}

uint64_t pkd_build_work(uint64_t n) {
  uint64_t work = n / 2;  // the nodes with children, each in its own subtree
  for (uint64_t first = 1, depth = 1; first < n; first = 2 * first + 1, ++depth)
    work += depth * (std::min(n, 2 * first + 1) - first);
  return work;
}

void build_pkd(std::span<PkdNode> nodes, const PkdBuildConfig& config, const PkdProgress& told) {
  Progress progress(pkd_build_work(nodes.size()), told ? 10 : 0,
                    [&](int percent) { told("building", percent); });
  progress.add(build_subtree(nodes, 0, config, std::max(config.threads, 1), progress));
}

PkdTree make_pkd_tree(std::span<const Sphere> spheres, const PkdBuildConfig& config) {
  return make_pkd_tree(
      spheres.size(), [&](uint64_t i) { return spheres[i]; }, config);
}

namespace pkd_detail {

void bound_subtree_radii(PkdTree& tree) {
  const uint64_t n = tree.radii.size();
  const uint64_t top = std::min(n, kPkdBoundNodes);
  tree.subtree_radius.assign(tree.radii.begin(), tree.radii.begin() + std::ptrdiff_t(top));
  std::span<float> bound = tree.subtree_radius;
  // A node below the top levels goes to its ancestor on their last level, then each top node
  // to its parent, the deepest first: no copy of the radii.
  const int last = pkd_depth(kPkdBoundNodes - 1);
  for (uint64_t i = top; i < n; ++i) {
    const uint64_t ancestor = ((i + 1) >> (pkd_depth(i) - last)) - 1;
    bound[ancestor] = std::max(bound[ancestor], tree.radii[i]);
  }
  for (uint64_t i = top; i-- > 1;) bound[(i - 1) / 2] = std::max(bound[(i - 1) / 2], bound[i]);
}

}  // namespace pkd_detail

}  // namespace bvhlab
