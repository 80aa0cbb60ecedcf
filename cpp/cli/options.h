#pragma once
// A program's command line through CLI11: "--name value" or "--name=value" options and "--flag"s,
// each declared once with its help, -h/--help (which wins over everything else on the line) and
// --version, and help wrapped at 80 columns. Every problem is a UsageError whose message is one
// line naming it. The options are declared up front and the line parsed once (parse), or, for a
// program that declares each option as it reads it, parsed again after each declaration
// (parse_declared) and refused only at the end for what no declaration took (refuse_rest).

#include <CLI/CLI.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli/exit_code.h"

namespace bvhlab::cli {

/* Names as help and error text: "a, b, c". */
std::string comma_list(const std::vector<std::string_view>& names);

/* `text` as a whole number, nothing before or after it; nullopt if it is not one. */
std::optional<uint64_t> whole_number(std::string_view text);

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
  /* What the words after the program's name ask for before any is parsed: help if -h or --help
     is among them, whatever else is; else the version if --version is; else a run. */
  static Request requested(const std::vector<std::string>& words);
  /* Parses argv. Help or the version if requested(); otherwise throws UsageError on an unknown
     option, a missing value, a repeat or a stray argument. */
  Request parse(int argc, const char* const* argv);
  /* Parses the words after the program's name by the options declared so far, leaving words no
     option takes, and repeats, to refuse_rest(). A word starting "--" is never taken as a
     value, as it may name an option declared later. Throws UsageError on a missing value. */
  void parse_declared(const std::vector<std::string>& words);
  /* Throws UsageError on what the last parse left: an unknown option, a stray argument, an
     option given twice. */
  void refuse_rest() const;

  bool given(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  /* The value as an integer in [lo, hi]; throws UsageError naming the option otherwise. */
  uint64_t integer(const std::string& name, uint64_t lo, uint64_t hi) const;
  /* The help, wrapped at 80 columns. */
  std::string help() const;

 private:
  /* Throws on a value left out or given to a flag; `later` says a word starting "--" may name
     an option not declared yet. */
  void check_values(const std::vector<std::string>& words, bool later) const;
  void parse_words(const std::vector<std::string>& words);

  CLI::App app_;
  std::map<std::string, std::string> values_;  // a map's nodes stay put: CLI11 writes into them
  std::map<std::string, CLI::Option*> options_;
};

}  // namespace bvhlab::cli
