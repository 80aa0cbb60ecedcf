#include "traverse.h"

#include <array>
#include <tuple>

#include "slab.h"
#include "traverse_recursive.h"
#include "traverse_stack.h"

namespace bvhlab {

namespace {

/* Each traversal kind wraps its template as a plain function of a box test: timed or counted. */
template <class Slab>
struct Recursive {
  static Hit fast(const SceneView& s, const Ray& r) {
    NoStats none{};
    return trace_recursive<Slab>(s, r, none);
  }
  static Hit counted(const SceneView& s, const Ray& r, TraversalStats& st) {
    return trace_recursive<Slab>(s, r, st);
  }
};

template <bool by_split_sign>
struct Stack {
  template <class Slab>
  struct Kind {
    static Hit fast(const SceneView& s, const Ray& r) {
      NoStats none{};
      return trace_stack<Slab, by_split_sign>(s, r, none);
    }
    static Hit counted(const SceneView& s, const Ray& r, TraversalStats& st) {
      return trace_stack<Slab, by_split_sign>(s, r, st);
    }
  };
};

template <class Slab>
struct NearestEntry {
  static Hit fast(const SceneView& s, const Ray& r) {
    NoStats none{};
    return trace_nearest_entry<Slab>(s, r, none);
  }
  static Hit counted(const SceneView& s, const Ray& r, TraversalStats& st) {
    return trace_nearest_entry<Slab>(s, r, st);
  }
};

/* The grid: every traversal with every box test. Adding either is one line here. */
using Slabs = std::tuple<SlabWilliams, SlabSmits, SlabMinMax, SlabMinMaxRobust, SlabSimd>;

template <template <class> class Kind, class... S>
void add_kind(std::vector<Traversal>& out, const char* name, std::tuple<S...>*) {
  (out.push_back({name, S::kName, &Kind<S>::fast, &Kind<S>::counted}), ...);
}

const std::vector<Traversal>& registry() {
  static const std::vector<Traversal> all = [] {
    std::vector<Traversal> out;
    add_kind<Recursive>(out, "recursive", static_cast<Slabs*>(nullptr));
    add_kind<Stack<false>::Kind>(out, "stack", static_cast<Slabs*>(nullptr));
    add_kind<Stack<true>::Kind>(out, "ordered_axis", static_cast<Slabs*>(nullptr));
    add_kind<NearestEntry>(out, "ordered_entry", static_cast<Slabs*>(nullptr));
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
