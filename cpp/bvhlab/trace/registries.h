#pragma once
// Every registry's names, as results record them (the benchmarks' JSON context, the tool's
// --list), so that the analysis takes names from the results and never keeps copies.

#include <string>
#include <utility>
#include <vector>

namespace bvhlab {

/* (key, names joined by commas in registry order, no spaces): bvhlab_builders,
   bvhlab_bvh_builders, bvhlab_pkd_builders, bvhlab_traversals, bvhlab_packet_traversals (those of
   the traversals that trace packets of rays), bvhlab_slabs, bvhlab_scene_families. */
std::vector<std::pair<std::string, std::string>> registry_names();

}  // namespace bvhlab
