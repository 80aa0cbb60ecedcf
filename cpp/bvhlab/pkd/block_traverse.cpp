#include "bvhlab/pkd/block_traverse.h"

#include "bvhlab/pkd/block_kernel.h"
#include "bvhlab/pkd/traverse.h"
#include "bvhlab/trace/batch.h"

namespace bvhlab {

namespace {

/* Flattened into AVX-512 code, so that the traversal and its block test inline together. */
struct Blocks {
  template <Query q, class Stats>
  BVHLAB_AVX512 __attribute__((flatten)) static Hit trace(const PkdView& tree, const Ray& r,
                                                          Stats& s) {
    return trace_pkd<q, PkdBlockAvx512>(tree, r, s);
  }
};

}  // namespace

void trace_pkd_avx512(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                      int threads) {
  EachRay<PkdView, Blocks>::trace(t, r, q, h, threads);
}
void count_pkd_avx512(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h,
                      std::span<TraversalStats> s, int threads) {
  EachRay<PkdView, Blocks>::counted(t, r, q, h, s, threads);
}

}  // namespace bvhlab
