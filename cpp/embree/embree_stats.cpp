#include "embree_stats.h"

#include <cstdio>
#include <cstdlib>

namespace bvhlab::embree {

namespace {

/* The line of `log` that starts (after spaces) with `prefix`, from `from` on; empty if none. */
std::string_view line_starting(std::string_view log, std::string_view prefix,
                               std::size_t from = 0) {
  for (std::size_t start = from; start < log.size();) {
    std::size_t end = log.find('\n', start);
    if (end == std::string_view::npos) end = log.size();
    std::string_view line = log.substr(start, end - start);
    line.remove_prefix(std::min(line.find_first_not_of(' '), line.size()));
    if (line.starts_with(prefix)) return line;
    start = end + 1;
  }
  return {};
}

/* The number after the first "<key> =" in `line`, or nullopt. */
std::optional<double> number_after(std::string_view line, std::string_view key) {
  const std::size_t at = line.find(key);
  if (at == std::string_view::npos) return std::nullopt;
  const std::size_t eq = line.find('=', at + key.size());
  if (eq == std::string_view::npos) return std::nullopt;
  const std::string rest(line.substr(eq + 1));
  char* end = nullptr;
  const double value = std::strtod(rest.c_str(), &end);
  if (end == rest.c_str()) return std::nullopt;
  return value;
}

}  // namespace

std::optional<TreeStats> parse_tree_stats(std::string_view log) {
  // "building BVH8<curve8v> using avx::BVH8HairBuilderSAH ..."
  const std::size_t building = log.find("building ");
  if (building == std::string_view::npos) return std::nullopt;
  const std::size_t from = building;
  const std::string_view head = line_starting(log, "building ", from);
  const std::string_view primitives = line_starting(log, "primitives =", from);
  const std::string_view total = line_starting(log, "total ", from);
  const std::string_view leaves = line_starting(log, "leaves ", from);
  if (head.empty() || primitives.empty() || total.empty() || leaves.empty()) return std::nullopt;

  TreeStats s;
  const std::size_t using_at = head.find(" using ");
  if (using_at != std::string_view::npos) {
    s.accel = std::string(head.substr(9, using_at - 9));
    std::string_view builder = head.substr(using_at + 7);
    builder = builder.substr(0, builder.find(' '));
    s.builder = std::string(builder);
  }
  const auto prims = number_after(primitives, "primitives");
  const auto depth = number_after(primitives, "depth");
  const auto sah = number_after(total, "sah");
  const auto nodes = number_after(total, "#nodes");
  const auto bytes = number_after(total, "#bytes/prim");
  const auto leaf_sah = number_after(leaves, "sah");
  const auto leaf_count = number_after(leaves, "#nodes");
  if (!prims || !depth || !sah || !nodes || !bytes || !leaf_sah || !leaf_count) return std::nullopt;
  s.primitives = uint64_t(*prims);
  s.depth = uint64_t(*depth);
  s.sah = *sah;
  s.nodes = uint64_t(*nodes);
  s.bytes_per_prim = *bytes;
  s.leaf_sah = *leaf_sah;
  s.leaves = uint64_t(*leaf_count);
  return s;
}

}  // namespace bvhlab::embree
