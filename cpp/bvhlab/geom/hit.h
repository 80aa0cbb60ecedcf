#pragma once
// The nearest hit along a ray, and what finding it cost.

#include <cstdint>
#include <limits>

namespace bvhlab {

inline constexpr uint32_t kNoHit = std::numeric_limits<uint32_t>::max();

/* A miss has prim == kNoHit; its t is then not meaningful. */
struct Hit {
  float t = std::numeric_limits<float>::infinity();
  uint32_t prim = kNoHit; /* the sphere's index in the scene */
  uint32_t leaf = kNoHit; /* the leaf that holds it */

  /* Nearest first; an exact tie in t goes to the lower primitive index. */
  bool improves_on(const Hit& best) const {
    return t < best.t || (t == best.t && prim < best.prim);
  }
};

/* Work done by one traversal; gathered only by the counted instantiation, never the timed one. */
struct TraversalStats {
  uint64_t nodes_visited = 0; /* interior nodes and leaves reached */
  uint64_t box_tests = 0;
  uint64_t sphere_tests = 0;

  TraversalStats& operator+=(const TraversalStats& o) {
    nodes_visited += o.nodes_visited;
    box_tests += o.box_tests;
    sphere_tests += o.sphere_tests;
    return *this;
  }
};

}  // namespace bvhlab
