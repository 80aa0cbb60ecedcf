#pragma once
// The P-k-d tree's single ray with its bottom levels tested a block at a time (block_kernel.h):
// the tree above them met as traverse.h meets it, each subtree of at most four levels with one
// AVX-512 sphere test of all its nodes.

#include <span>

#include "bvhlab/trace/batch_fn.h"

namespace bvhlab {

/* pkd_avx512 over a PkdView: every ray's nearest hit bit for bit the single ray's. */
void trace_pkd_avx512(const TreeView&, std::span<const Ray>, Query, std::span<Hit>, int);
void count_pkd_avx512(const TreeView&, std::span<const Ray>, Query, std::span<Hit>,
                      std::span<TraversalStats>, int);

}  // namespace bvhlab
