#include "bvhlab/homework/traverse.h"

#include <tuple>

#include "bvhlab/geom/slab.h"
#include "bvhlab/homework/traverse_recursive.h"
#include "bvhlab/homework/traverse_stack.h"

namespace bvhlab {

namespace {

/* Each traversal names its template; Entry makes it two plain functions of one box test. */
struct Recursive {
  template <class Slab, class Stats>
  static Hit trace(const SceneView& s, const Ray& r, Stats& st) {
    return trace_recursive<Slab>(s, r, st);
  }
};
template <bool by_split_sign>
struct Stack {
  template <class Slab, class Stats>
  static Hit trace(const SceneView& s, const Ray& r, Stats& st) {
    return trace_stack<Slab, by_split_sign>(s, r, st);
  }
};
struct NearestEntry {
  template <class Slab, class Stats>
  static Hit trace(const SceneView& s, const Ray& r, Stats& st) {
    return trace_nearest_entry<Slab>(s, r, st);
  }
};

template <class Kind, class Slab>
struct Entry {
  static Hit fast(const SceneView& s, const Ray& r) {
    NoStats none{};
    return Kind::template trace<Slab>(s, r, none);
  }
  static Hit counted(const SceneView& s, const Ray& r, TraversalStats& st) {
    return Kind::template trace<Slab>(s, r, st);
  }
};

/* The grid: every traversal with every box test. Adding either is one line here. */
using Slabs = std::tuple<SlabWilliams, SlabSmits, SlabMinMax, SlabMinMaxRobust, SlabSimd>;

template <class Kind, class... S>
void add_kind(std::vector<Traversal>& out, const char* name, std::tuple<S...>* = nullptr) {
  (out.push_back({name, S::kName, &Entry<Kind, S>::fast, &Entry<Kind, S>::counted}), ...);
}

const std::vector<Traversal>& registry() {
  static const std::vector<Traversal> all = [] {
    std::vector<Traversal> out;
    const auto slabs = static_cast<Slabs*>(nullptr);
    add_kind<Recursive>(out, "recursive", slabs);
    add_kind<Stack<false>>(out, "stack", slabs);
    add_kind<Stack<true>>(out, "ordered_axis", slabs);
    add_kind<NearestEntry>(out, "ordered_entry", slabs);
    return out;
  }();
  return all;
}

}  // namespace

void gather_leaf_spheres(std::span<const Node> nodes, std::span<const Sphere> spheres,
                         std::span<Sphere> out) {
  for (std::size_t i = 0; i < nodes.size(); ++i) out[i] = spheres[nodes[i].prim()];
}

Buffer<Sphere> spheres_in_leaf_order(std::span<const Node> nodes, std::span<const Sphere> spheres) {
  Buffer<Sphere> ordered(nodes.size());
  gather_leaf_spheres(nodes, spheres, ordered);
  return ordered;
}

std::vector<std::string_view> traversal_names() {
  std::vector<std::string_view> names;
  for (const Traversal& t : registry())
    if (names.empty() || names.back() != t.name) names.push_back(t.name);
  return names;
}

std::vector<std::string_view> slab_names() {
  std::vector<std::string_view> names;
  for (const Traversal& t : registry())
    if (t.name == registry().front().name) names.push_back(t.slab);
  return names;
}

const Traversal* find_traversal(std::string_view name, std::string_view slab) {
  for (const Traversal& t : registry())
    if (t.name == name && t.slab == slab) return &t;
  return nullptr;
}

}  // namespace bvhlab
