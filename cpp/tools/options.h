#pragma once
// bvhlab-render's command line through CLI11: "--name value" or "--name=value" options and
// "--flag"s, each declared once with its help, and -h/--help and --version. Every problem is a
// UsageError whose message is one line naming it.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <map>
#include <string>

#include "cli/exit_code.h"

namespace bvhlab::cli {

class Options {
 public:
  Options(const std::string& program, const std::string& description);

  /* Declares --name taking a value, with its default ("" for none), the value's name in the
     help (N, NAME, PATH) and its help. */
  void value(const std::string& name, const std::string& fallback, const std::string& value_name,
             const std::string& help);
  /* Declares --name taking no value. */
  void flag(const std::string& name, const std::string& help);
  /* Text after the options in --help: what the output means, the exit statuses. */
  void footer(const std::string& text);

  enum class Request { run, help, version };
  /* Parses argv. -h or --help anywhere is a request for help, whatever else the line holds;
     then --version; otherwise throws UsageError on an unknown option, a missing value, a
     repeat or a stray argument. */
  Request parse(int argc, const char* const* argv);

  bool given(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  /* The value as an integer in [lo, hi]; throws UsageError naming the option otherwise. */
  uint64_t integer(const std::string& name, uint64_t lo, uint64_t hi) const;
  /* The help, wrapped at 80 columns. */
  std::string help() const;

 private:
  CLI::App app_;
  std::map<std::string, std::string> values_;  // a map's nodes stay put: CLI11 writes into them
  std::map<std::string, CLI::Option*> options_;
};

}  // namespace bvhlab::cli
