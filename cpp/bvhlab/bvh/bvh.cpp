#include "bvhlab/bvh/bvh.h"

#include <array>

#include "bvhlab/homework/node.h"
#include "bvhlab/util/registry.h"

namespace bvhlab {

namespace {

constexpr std::array kBvhBuilders{
    BvhBuilderInfo{"sah_binned",
                   "binned SAH (Wald 2007): centroid bins on each axis, best of the three",
                   build_sah_binned, 32},
    // Three sorted orders of references, the suffix costs, the sides, and then either the sort's
    // keys and a partition scratch or, on several threads once the keys are freed, two scratches:
    // the peak on several threads (one thread's is 16 bytes less).
    BvhBuilderInfo{"sah_sweep", "full sweep SAH: every split of each axis' sorted order",
                   build_sah_sweep, 3 * 32 + 3 * 4 + 1 + 2 * 32},
    // sah_sweep's buffers but the second scratch, which buffer holds each large node, and each
    // swept reference's index; the keys of the run it sorts, below 2^12 primitives, are few.
    BvhBuilderInfo{"sah_hybrid",
                   "binned SAH (32 bins) at nodes of 2^12 primitives or more, sweep SAH below",
                   build_sah_hybrid, 3 * 32 + 3 * 4 + 1 + 32 + 1 + 4},
    BvhBuilderInfo{"lbvh",
                   "LBVH (Karras 2012): 30-bit Morton codes, split at the highest differing bit",
                   build_lbvh, 16},
    // Named apart from the homework builder ("homework"), whose tree it is. Its scratch: the
    // implicit tree's slots (homework/node.h).
    BvhBuilderInfo{"homework_bvh",
                   "the homework builder's tree (median splits, axes cycling x, y, z, one sphere "
                   "a leaf) as a Bvh",
                   build_homework_bvh, sizeof(Node), 1},
};

}  // namespace

std::span<const BvhBuilderInfo> bvh_builders() {
  return kBvhBuilders;
}

const BvhBuilderInfo* find_bvh_builder(std::string_view name) {
  return find_named(bvh_builders(), name);
}

}  // namespace bvhlab
