#include "args.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace bvhlab::bench {

void usage_error(const std::string& message) {
  std::fprintf(stderr, "bvhlab bench: %s\n", message.c_str());
  std::exit(2);
}

ExperimentArgs::ExperimentArgs(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    if (arg.rfind("--", 0) != 0 || eq == std::string::npos)
      usage_error("unrecognised argument '" + arg + "' (experiment flags are --name=a,b,c)");
    given_[arg.substr(2, eq - 2)] = arg.substr(eq + 1);
  }
}

std::vector<uint64_t> ExperimentArgs::integers(const std::string& name,
                                               std::vector<uint64_t> fallback, uint64_t lo,
                                               uint64_t hi) {
  used_.insert(name);
  const auto it = given_.find(name);
  if (it == given_.end()) return fallback;
  std::vector<uint64_t> out;
  std::stringstream items(it->second);
  for (std::string item; std::getline(items, item, ',');) {
    uint64_t x = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), x);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size() || x < lo || x > hi)
      usage_error("--" + name + ": '" + item + "' is not a whole number from " +
                  std::to_string(lo) + " to " + std::to_string(hi));
    out.push_back(x);
  }
  if (out.empty()) usage_error("--" + name + " is empty");
  return out;
}

std::vector<std::string> ExperimentArgs::words(const std::string& name,
                                               std::vector<std::string> fallback) {
  used_.insert(name);
  const auto it = given_.find(name);
  if (it == given_.end()) return fallback;
  std::vector<std::string> out;
  std::stringstream items(it->second);
  for (std::string item; std::getline(items, item, ',');) {
    if (item.empty()) usage_error("--" + name + " has an empty item");
    out.push_back(item);
  }
  if (out.empty()) usage_error("--" + name + " is empty");
  return out;
}

void ExperimentArgs::reject_unused() const {
  for (const auto& [name, value] : given_)
    if (!used_.contains(name)) usage_error("unknown flag --" + name + " for this experiment");
}

}  // namespace bvhlab::bench
