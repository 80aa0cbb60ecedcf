#pragma once
// Builders of the complete tree, chosen by name. Each takes the leaves (one box and primitive
// index a slot, in any order) and rearranges them in place into the tree of node.h: it knows
// nothing of spheres, allocates nothing, and the same input always gives the same tree.

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "bvhlab/homework/node.h"
#include "bvhlab/homework/partition.h"

namespace bvhlab {

struct BuildConfig {
  /* Quickselect sorts subarrays of at most this many elements by insertion (1 to kMaxCutoff). */
  std::size_t cutoff = kDefaultCutoff;
  /* Threads to build with; the tree is the same for any count. */
  int threads = 1;
};

using BuildFn = void (*)(std::span<Node> slots, const BuildConfig& config);

struct BuilderInfo {
  std::string_view name;
  std::string_view description;
  BuildFn build;
};

/* Every builder; the first is the homework's. */
std::span<const BuilderInfo> builders();
/* The builder with this name, or nullptr. */
const BuilderInfo* find_builder(std::string_view name);

/* Slot i = {boxes[i], i}: the input every builder takes. */
void fill_leaves(std::span<const Aabb> boxes, std::span<Node> slots);

/* Convenience for tests and small tools: copies the boxes, builds, returns the tree. */
CompleteTree build_tree(const BuilderInfo& builder, std::span<const Aabb> boxes,
                        const BuildConfig& config = {});

/* The variants, one function each (build_homework.cpp). */
void build_homework(std::span<Node> slots, const BuildConfig& config);
void build_nth_element(std::span<Node> slots, const BuildConfig& config);
void build_sort(std::span<Node> slots, const BuildConfig& config);
void build_longest_axis(std::span<Node> slots, const BuildConfig& config);
void build_presort(std::span<Node> slots, const BuildConfig& config);  // build_presort.cpp

/* The last step of a builder that orders the leaves by other means: writes the interior boxes
   and (cycling) split axes over slots already in leaf order. */
void write_interior_nodes(std::span<Node> slots);

}  // namespace bvhlab
