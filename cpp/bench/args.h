#pragma once
// An experiment's own flags, "--name=a,b,c", read after Google Benchmark has taken its own.
// A malformed or unknown flag ends the run with one line and exit status 2.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace bvhlab::bench {

class ExperimentArgs {
 public:
  ExperimentArgs(int argc, char** argv);

  /* The comma-separated whole numbers of --name, each in [lo, hi]; `fallback` if not given. */
  std::vector<uint64_t> integers(const std::string& name, std::vector<uint64_t> fallback,
                                 uint64_t lo = 1, uint64_t hi = UINT64_MAX);
  /* The comma-separated words of --name; `fallback` if not given. */
  std::vector<std::string> words(const std::string& name, std::vector<std::string> fallback);
  /* Fails on any flag that no call above asked for. */
  void reject_unused() const;

 private:
  std::map<std::string, std::string> given_;
  std::set<std::string> used_;
};

/* Prints "bvhlab bench: <message>" and exits with status 2. */
[[noreturn]] void usage_error(const std::string& message);

}  // namespace bvhlab::bench
