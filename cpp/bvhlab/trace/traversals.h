#pragma once
// The one registry of traversals: every traversal of every tree kind (the homework tree's with
// each box test, the explicit BVH's single rays and packets, the 8-wide BVH's, the P-k-d
// tree's, and Embree's where Embree is built), one table in trace/traversals.cpp, listed fastest
// first within each tree kind, looked up with util/registry.h.

#include <span>
#include <string_view>
#include <vector>

#include "bvhlab/trace/batch.h"

namespace bvhlab {

/* The table, in registry order: tree kind by tree kind, fastest first within each; a homework
   traversal has one line per box test, in slab_names() order. */
std::span<const Traversal> traversals();

/* The line with this name or alias (an alias is its fastest supported line) and, where it
   takes a box test, this one; nullptr if there is none. The slab is not looked at elsewhere. */
const Traversal* find_traversal(std::string_view name, std::string_view slab = kDefaultSlab);
/* The first line of this kind the CPU supports; the last of the kind if none is, which is
   always a portable one. Throws std::invalid_argument for a kind with no lines (Embree's, where
   it was not built). */
const Traversal& fastest_traversal(TreeKind kind);

/* Each traversal's name once, in registry order: of one tree kind, or of all. */
std::vector<std::string_view> traversal_names(TreeKind kind = TreeKind::homework);
std::vector<std::string_view> all_traversal_names();
/* The names of the traversals that trace packets of rays (Traversal::traces_packets), each
   once, in registry order: of one tree kind, or of all. */
std::vector<std::string_view> packet_traversal_names(TreeKind kind);
std::vector<std::string_view> all_packet_traversal_names();
/* The aliases of one tree kind ("packet16", "wide8"), in registry order. */
std::vector<std::string_view> traversal_aliases(TreeKind kind);
/* The homework tree's box tests (geom/slab.h's Slabs), the first the homework's. */
std::vector<std::string_view> slab_names();
/* The tree kind's name, as kTreeKindNames. */
std::string_view tree_kind_name(TreeKind kind);

/* Whether the traversal of this name (or alias) takes a box test; false for an unknown name. */
bool takes_slab(std::string_view traversal);

/* The in-situ ablation of the box test, not a line of the table: the homework's recursive
   traversal with the Williams test evaluated twice at every box (geom/slab.h's SlabTwice). Its
   hits, and its counters (one box test a box), are recursive/williams's bit for bit; what it
   takes longer is the box test's own cost. Named "recursive_box_test_twice", box test
   "williams_twice"; no lookup above finds it. */
const Traversal& box_test_twice_traversal();

}  // namespace bvhlab
