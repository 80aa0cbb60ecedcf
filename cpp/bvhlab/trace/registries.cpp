#include "bvhlab/trace/registries.h"

#include <string_view>

#include "bvhlab/bvh/bvh.h"
#include "bvhlab/homework/build.h"
#include "bvhlab/pkd/build.h"
#include "bvhlab/scene/scene_family.h"
#include "bvhlab/trace/traversals.h"

namespace bvhlab {

namespace {

template <class Names>
std::string joined(const Names& names) {
  std::string out;
  for (const auto& name : names) (out += out.empty() ? "" : ",") += name;
  return out;
}

template <class Entries>
std::vector<std::string_view> names_of(const Entries& entries) {
  std::vector<std::string_view> names;
  for (const auto& e : entries) names.push_back(e.name);
  return names;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> registry_names() {
  return {{"bvhlab_builders", joined(names_of(builders()))},
          {"bvhlab_bvh_builders", joined(names_of(bvh_builders()))},
          {"bvhlab_pkd_builders", joined(names_of(pkd_builders()))},
          {"bvhlab_traversals", joined(all_traversal_names())},
          {"bvhlab_packet_traversals", joined(all_packet_traversal_names())},
          {"bvhlab_slabs", joined(slab_names())},
          {"bvhlab_scene_families", joined(names_of(scene_families()))}};
}

}  // namespace bvhlab
