#include "bvhlab/trace/registries.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bvhlab/trace/traversals.h"

namespace bvhlab {
namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  return items;
}

TEST(Registries, EveryKeyIsCommaSeparatedNamesEachOnce) {
  const auto recorded = registry_names();
  std::set<std::string> keys;
  for (const auto& [key, names] : recorded) {
    EXPECT_TRUE(keys.insert(key).second) << key << " twice";
    const std::vector<std::string> items = split(names);
    EXPECT_FALSE(items.empty()) << key;
    EXPECT_EQ(std::set<std::string>(items.begin(), items.end()).size(), items.size()) << key;
    for (const std::string& item : items)
      EXPECT_TRUE(!item.empty() && item.find(' ') == std::string::npos) << key << ": " << names;
  }
  EXPECT_EQ(keys,
            (std::set<std::string>{"bvhlab_builders", "bvhlab_bvh_builders", "bvhlab_pkd_builders",
                                   "bvhlab_traversals", "bvhlab_packet_traversals", "bvhlab_slabs",
                                   "bvhlab_scene_families"}));
}

// The packet traversals recorded are the registry's lines that trace packets, in its order.
TEST(Registries, PacketTraversalsAreTheTraversalsThatTracePackets) {
  std::map<std::string, std::string> recorded;
  for (const auto& [key, names] : registry_names()) recorded[key] = names;
  std::vector<std::string> want;
  for (const std::string& name : split(recorded.at("bvhlab_traversals")))
    if (find_traversal(name)->traces_packets()) want.push_back(name);
  EXPECT_EQ(split(recorded.at("bvhlab_packet_traversals")), want);
  EXPECT_NE(std::find(want.begin(), want.end(), "packet16_scalar"), want.end());
  EXPECT_EQ(std::find(want.begin(), want.end(), "binary"), want.end());
}

}  // namespace
}  // namespace bvhlab
