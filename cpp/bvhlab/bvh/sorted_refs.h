#pragma once
// The primitives' references sorted by centroid on one axis: what the sweep SAH builders start
// from, so that each node's run of every order stays sorted as it is partitioned.

#include <cstdint>
#include <span>

#include "bvhlab/bvh/prim_ref.h"
#include "bvhlab/geom/aabb.h"
#include "bvhlab/util/buffer.h"

namespace bvhlab {

/* The references of `boxes` by centroid on `axis` (0 to 2), ties in index order, using the two
   key buffers given (boxes.size() each). The same order on any thread count. */
Buffer<PrimRef> sorted_by(std::span<const Aabb> boxes, int axis, Buffer<uint64_t>& a,
                          Buffer<uint64_t>& b, int threads);

/* A run of references by centroid on `axis` (0 to 2), ties in the run's order, into `out` (as
   long, apart from `run`): a radix sort of the run alone, for the runs a builder reaches one by
   one, using 16 bytes a reference of keys while it runs. */
void sort_refs(std::span<const PrimRef> run, int axis, std::span<PrimRef> out);

}  // namespace bvhlab
