#pragma once
// A small command-line parser: "--name value" pairs and "--flag"s, each declared once with its
// help text. Every error is a UsageError whose message is one line naming the problem.

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace bvhlab::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Options {
 public:
  /* Declares --name taking a value, with its default ("" for none) and help. */
  void value(const std::string& name, const std::string& fallback, const std::string& help);
  /* Declares --name taking no value. */
  void flag(const std::string& name, const std::string& help);

  /* Parses argv; throws UsageError on an unknown option, a missing value or a repeat. */
  void parse(int argc, const char* const* argv);

  bool given(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  /* The value as an integer in [lo, hi]; throws UsageError naming the option otherwise. */
  uint64_t integer(const std::string& name, uint64_t lo, uint64_t hi) const;
  /* One line per option, for --help. */
  std::string help() const;

 private:
  struct Spec {
    bool takes_value;
    std::string value;
    std::string help;
    bool given = false;
  };
  const Spec& spec(const std::string& name) const;
  std::map<std::string, Spec> specs_;
  std::vector<std::string> order_;
};

}  // namespace bvhlab::cli
