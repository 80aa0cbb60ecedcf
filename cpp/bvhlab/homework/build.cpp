#include "bvhlab/homework/build.h"

#include <array>

#include "bvhlab/util/registry.h"

namespace bvhlab {

namespace {

constexpr std::array kBuilders{
    BuilderInfo{"homework",
                "quickselect, median of three, insertion sort at the cutoff; axes cycle x, y, z",
                build_homework},
    BuilderInfo{"nth_element", "std::nth_element partitions; axes cycle", build_nth_element},
    BuilderInfo{"sort", "std::sort of every subarray; axes cycle", build_sort},
    BuilderInfo{"presort", "each axis sorted once up front, then stable partitions; axes cycle",
                build_presort},
    BuilderInfo{"longest_axis", "quickselect; each node cut along its box's longest extent",
                build_longest_axis},
};

}  // namespace

std::span<const BuilderInfo> builders() {
  return kBuilders;
}

const BuilderInfo* find_builder(std::string_view name) {
  return find_named(builders(), name);
}

void fill_leaves(std::span<const Aabb> boxes, std::span<Node> slots) {
  for (std::size_t i = 0; i < boxes.size(); ++i) slots[i] = {boxes[i], uint32_t(i)};
}

CompleteTree build_tree(const BuilderInfo& builder, std::span<const Aabb> boxes,
                        const BuildConfig& config) {
  CompleteTree tree{Buffer<Node>(boxes.size())};
  fill_leaves(boxes, tree.nodes);
  builder.build(tree.nodes, config);
  return tree;
}

}  // namespace bvhlab
