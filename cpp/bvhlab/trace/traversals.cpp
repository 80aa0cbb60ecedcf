#include "bvhlab/trace/traversals.h"

#include <stdexcept>
#include <string>
#include <tuple>

#include "bvhlab/bvh/packet/traverse.h"
#include "bvhlab/bvh/traverse.h"
#include "bvhlab/bvh/wide/traverse.h"
#include "bvhlab/geom/slab.h"
#include "bvhlab/homework/traverse_recursive.h"
#include "bvhlab/homework/traverse_stack.h"
#include "bvhlab/pkd/block_traverse.h"
#include "bvhlab/pkd/packet_traverse.h"
#include "bvhlab/pkd/traverse.h"
#include "bvhlab/trace/sorted.h"
#include "bvhlab/util/cpu_features.h"
#include "bvhlab/util/registry.h"
#if BVHLAB_WITH_EMBREE
#include "embree/embree_spheres.h"
#endif

namespace bvhlab {

namespace {

/* Each homework traversal names its template; EachRay makes it batch functions per box test. */
template <class Slab>
struct Recursive {
  template <Query q, class Stats>
  static Hit trace(const SceneView& s, const Ray& r, Stats& st) {
    return trace_recursive<Slab, q>(s, r, st);
  }
};
template <class Slab>
struct Stack {
  template <Query q, class Stats>
  static Hit trace(const SceneView& s, const Ray& r, Stats& st) {
    return trace_stack<Slab, false, q>(s, r, st);
  }
};
template <class Slab>
struct OrderedAxis {
  template <Query q, class Stats>
  static Hit trace(const SceneView& s, const Ray& r, Stats& st) {
    return trace_stack<Slab, true, q>(s, r, st);
  }
};
template <class Slab>
struct OrderedEntry {
  template <Query q, class Stats>
  static Hit trace(const SceneView& s, const Ray& r, Stats& st) {
    return trace_nearest_entry<Slab, q>(s, r, st);
  }
};
/* The explicit BVH's single-ray traversal, with the Williams test as every bvhlab kernel. */
struct Binary {
  template <Query q, class Stats>
  static Hit trace(const BvhView& b, const Ray& r, Stats& st) {
    return trace_bvh<SlabWilliams, q>(b, r, st);
  }
};

/* The P-k-d tree's traversal: split planes, no boxes. */
struct Pkd {
  template <Query q, class Stats>
  static Hit trace(const PkdView& tree, const Ray& r, Stats& st) {
    return trace_pkd<q>(tree, r, st);
  }
};

/* One line per box test of Slabs for the homework traversal Kind. */
template <template <class> class Kind, class... S>
void add_homework(std::vector<Traversal>& out, std::string_view name, std::tuple<S...>*) {
  (out.push_back({name, TreeKind::homework, 1, S::kName, true, "", kClosestAndAny, true,
                  cpu_has_any, &EachRay<SceneView, Kind<S>>::trace,
                  &EachRay<SceneView, Kind<S>>::counted}),
   ...);
}

#if BVHLAB_WITH_EMBREE
void embree_trace1(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h, int n) {
  std::get<const embree::EmbreeSpheres*>(t)->trace1(r, q, h, n);
}
void embree_trace16(const TreeView& t, std::span<const Ray> r, Query q, std::span<Hit> h, int n) {
  std::get<const embree::EmbreeSpheres*>(t)->trace16(r, q, h, n);
}
std::vector<Hit> embree_image1(const TreeView& t, const Camera& camera, int n) {
  return std::get<const embree::EmbreeSpheres*>(t)->image1(camera, n);
}
std::vector<Hit> embree_image16(const TreeView& t, const Camera& camera, int n) {
  return std::get<const embree::EmbreeSpheres*>(t)->image16(camera, n);
}
#endif

/* The one table. A new traversal is one line here; a new box test one type in slab.h's Slabs. */
std::vector<Traversal> make_table() {
  std::vector<Traversal> t;
  const auto slabs = static_cast<Slabs*>(nullptr);
  // Each line in Traversal's order: name, tree kind, rays a packet, box test, takes_slab, alias,
  // queries, any-hit exits early, CPU check, then the timed and the counted batch function (and
  // Embree's image).
  add_homework<OrderedAxis>(t, "ordered_axis", slabs);
  add_homework<OrderedEntry>(t, "ordered_entry", slabs);
  add_homework<Stack>(t, "stack", slabs);
  add_homework<Recursive>(t, "recursive", slabs);
  t.push_back({"packet16_avx512", TreeKind::bvh, 16, "williams", false, "packet16", kClosestAndAny,
               true, cpu_has_avx512, trace_packet16_avx512, count_packet16_avx512});
  t.push_back({"packet16_scalar", TreeKind::bvh, 16, "williams", false, "packet16", kClosestAndAny,
               true, cpu_has_any, trace_packet16_scalar, count_packet16_scalar});
  // The packet traversals again on the batch sorted for coherence (trace/sorted.h): for
  // incoherent rays; on an image the sort only costs.
  t.push_back({"sorted_packet16_avx512", TreeKind::bvh, 16, "williams", false, "sorted_packet16",
               kClosestAndAny, true, cpu_has_avx512, sorted_trace<trace_packet16_avx512>,
               sorted_count<count_packet16_avx512>});
  t.push_back({"sorted_packet16_scalar", TreeKind::bvh, 16, "williams", false, "sorted_packet16",
               kClosestAndAny, true, cpu_has_any, sorted_trace<trace_packet16_scalar>,
               sorted_count<count_packet16_scalar>});
  t.push_back({"binary", TreeKind::bvh, 1, "williams", false, "", kClosestAndAny, true, cpu_has_any,
               &EachRay<BvhView, Binary>::trace, &EachRay<BvhView, Binary>::counted});
  t.push_back({"wide8_avx512", TreeKind::wide_bvh, 1, "williams", false, "wide8", kClosestAndAny,
               true, cpu_has_avx512, trace_wide8_avx512, count_wide8_avx512});
  t.push_back({"wide8_avx2", TreeKind::wide_bvh, 1, "williams", false, "wide8", kClosestAndAny,
               true, cpu_has_avx2, trace_wide8_avx2, count_wide8_avx2});
  t.push_back({"wide8_scalar", TreeKind::wide_bvh, 1, "williams", false, "wide8", kClosestAndAny,
               true, cpu_has_any, trace_wide8_scalar, count_wide8_scalar});
#if BVHLAB_WITH_EMBREE
  t.push_back({"rtcIntersect16", TreeKind::embree, 16, "embree", false, "", kClosestAndAny, true,
               cpu_has_any, embree_trace16, nullptr, embree_image16});
  t.push_back({"rtcIntersect1", TreeKind::embree, 1, "embree", false, "", kClosestAndAny, true,
               cpu_has_any, embree_trace1, nullptr, embree_image1});
#endif
  t.push_back({"pkd_avx512", TreeKind::pkd, 1, "planes", false, "", kClosestAndAny, true,
               cpu_has_avx512, trace_pkd_avx512, count_pkd_avx512});
  t.push_back({"pkd_packet16_avx512", TreeKind::pkd, 16, "planes", false, "pkd_packet16",
               kClosestAndAny, true, cpu_has_avx512, trace_pkd_packet16_avx512,
               count_pkd_packet16_avx512});
  t.push_back({"pkd_packet16_scalar", TreeKind::pkd, 16, "planes", false, "pkd_packet16",
               kClosestAndAny, true, cpu_has_any, trace_pkd_packet16_scalar,
               count_pkd_packet16_scalar});
  t.push_back({"pkd", TreeKind::pkd, 1, "planes", false, "", kClosestAndAny, true, cpu_has_any,
               &EachRay<PkdView, Pkd>::trace, &EachRay<PkdView, Pkd>::counted});
  return t;
}

const std::vector<Traversal>& table() {
  static const std::vector<Traversal> all = make_table();
  return all;
}

/* The line of `lines` (one traversal's) with this box test, or nullptr. */
const Traversal* find_slab(std::span<const Traversal> lines, std::string_view slab) {
  for (const Traversal& t : lines)
    if (t.slab == slab) return &t;
  return nullptr;
}

/* The lines from the first for which `in` holds to the last of that run: each tree kind's lines,
   and each alias's, are consecutive (the registry test checks it). */
template <class In>
std::span<const Traversal> run_of(In in) {
  const std::span<const Traversal> all = table();
  std::size_t first = 0;
  while (first < all.size() && !in(all[first])) ++first;
  std::size_t end = first;
  while (end < all.size() && in(all[end])) ++end;
  return all.subspan(first, end - first);
}

/* Those of `names` whose lines trace packets; a traversal's lines all trace alike. */
std::vector<std::string_view> packets_among(std::vector<std::string_view> names) {
  std::erase_if(names, [](std::string_view n) { return !find_traversal(n)->traces_packets(); });
  return names;
}

}  // namespace

std::span<const Traversal> traversals() {
  return table();
}

const Traversal* find_traversal(std::string_view name, std::string_view slab) {
  const std::span<const Traversal> named =
      run_of([&](const Traversal& t) { return t.name == name; });
  if (!named.empty()) return named.front().takes_slab ? find_slab(named, slab) : &named.front();
  const std::span<const Traversal> aliased =
      run_of([&](const Traversal& t) { return !t.alias.empty() && t.alias == name; });
  return aliased.empty() ? nullptr : &first_supported(aliased);
}

const Traversal& fastest_traversal(TreeKind kind) {
  const std::span<const Traversal> lines =
      run_of([&](const Traversal& t) { return t.tree == kind; });
  if (lines.empty())
    throw std::invalid_argument(std::string("no traversal of the ") + kTreeKindNames[int(kind)] +
                                " tree was built");
  return first_supported(lines);
}

std::vector<std::string_view> all_traversal_names() {
  std::vector<std::string_view> names;
  for (const Traversal& t : table())
    if (names.empty() || names.back() != t.name) names.push_back(t.name);
  return names;
}

std::vector<std::string_view> traversal_names(TreeKind kind) {
  std::vector<std::string_view> names;
  for (const Traversal& t : table())
    if (t.tree == kind && (names.empty() || names.back() != t.name)) names.push_back(t.name);
  return names;
}

std::vector<std::string_view> packet_traversal_names(TreeKind kind) {
  return packets_among(traversal_names(kind));
}

std::vector<std::string_view> all_packet_traversal_names() {
  return packets_among(all_traversal_names());
}

std::vector<std::string_view> traversal_aliases(TreeKind kind) {
  std::vector<std::string_view> names;
  for (const Traversal& t : table())
    if (t.tree == kind && !t.alias.empty() && (names.empty() || names.back() != t.alias))
      names.push_back(t.alias);
  return names;
}

std::vector<std::string_view> slab_names() {
  return std::apply([](auto... slab) { return std::vector<std::string_view>{slab.kName...}; },
                    Slabs{});
}

std::string_view tree_kind_name(TreeKind kind) {
  return kTreeKindNames[int(kind)];
}

bool takes_slab(std::string_view traversal) {
  const Traversal* t = find_traversal(traversal);
  return t != nullptr && t->takes_slab;
}

const Traversal& box_test_twice_traversal() {
  // Its box test is fixed, as a BVH line's is: takes_slab is false.
  using Twice = Recursive<SlabTwice<SlabWilliams>>;
  static const Traversal line{"recursive_box_test_twice",
                              TreeKind::homework,
                              1,
                              "williams_twice",
                              false,
                              "",
                              kClosestAndAny,
                              true,
                              cpu_has_any,
                              &EachRay<SceneView, Twice>::trace,
                              &EachRay<SceneView, Twice>::counted};
  return line;
}

}  // namespace bvhlab
