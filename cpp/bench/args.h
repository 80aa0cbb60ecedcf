#pragma once
// An experiment binary's command line: the shared one (cli/options.h: -h/--help, which wins over
// everything else on the line, --version, one-line errors), Google Benchmark's
// --benchmark_NAME=VALUE flags, and the experiment's own, "--name a,b,c" or "--name=a,b,c",
// declared by the calls that read them. A malformed or unknown flag ends the run with one line
// and exit status 2.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cli/options.h"

namespace bvhlab::bench {

class ExperimentArgs {
 public:
  /* Prints the version and exits on --version (unless help is asked for too); lets Google
     Benchmark take its flags; keeps the rest for the calls below. */
  ExperimentArgs(int argc, char** argv);

  /* The comma-separated whole numbers of --name, each in [lo, hi]; `fallback` if not given. */
  std::vector<uint64_t> integers(const std::string& name, std::vector<uint64_t> fallback,
                                 uint64_t lo = 1, uint64_t hi = UINT64_MAX);
  /* The one whole number of --name, in [lo, hi]; `fallback` if not given. A list is a usage
     error: the experiment would measure its first alone. */
  uint64_t integer(const std::string& name, uint64_t fallback, uint64_t lo = 1,
                   uint64_t hi = UINT64_MAX);
  /* The comma-separated words of --name; `fallback` if not given. */
  std::vector<std::string> words(const std::string& name, std::vector<std::string> fallback);
  /* With -h or --help, prints the help (every flag the calls above declared) and exits 0;
     otherwise fails on any flag that no call above asked for, and records every flag's value,
     defaults included, in the results' context as `bvhlab_args` (a JSON object of string
     lists), so a results file says what its run set out to measure. */
  void reject_unused();
  /* The flags' values as read so far, defaults included, in the order they were declared: the
     JSON object reject_unused records. */
  std::string used_json() const;

 private:
  /* Declares --name and returns its text, "" if not given. */
  const std::string& declare(const std::string& name, const std::string& help,
                             const std::string& value_name = "LIST");
  /* integers() or, with `one`, integer()'s list, each declared with its own help. */
  std::vector<uint64_t> read_integers(const std::string& name, std::vector<uint64_t> fallback,
                                      uint64_t lo, uint64_t hi, bool one);

  cli::Options options_;
  std::vector<std::string> args_;  // the experiment's flags, Google Benchmark's taken out
  std::vector<std::pair<std::string, std::vector<std::string>>> used_;
  bool help_ = false;
};

/* Prints "bvhlab bench: <message>" and exits with status 2. */
[[noreturn]] void usage_error(const std::string& message);

}  // namespace bvhlab::bench
