#include "options.h"

#include <charconv>

namespace bvhlab::cli {

void Options::value(const std::string& name, const std::string& fallback, const std::string& help) {
  specs_[name] = {true, fallback, help};
  order_.push_back(name);
}

void Options::flag(const std::string& name, const std::string& help) {
  specs_[name] = {false, "", help};
  order_.push_back(name);
}

void Options::parse(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + arg + "'");
    const auto it = specs_.find(arg.substr(2));
    if (it == specs_.end()) throw UsageError("unknown option '" + arg + "' (see --help)");
    Spec& s = it->second;
    if (s.given) throw UsageError("option '" + arg + "' given twice");
    s.given = true;
    if (!s.takes_value) continue;
    if (i + 1 >= argc || std::string(argv[i + 1]).rfind("--", 0) == 0)
      throw UsageError("option '" + arg + "' needs a value");
    s.value = argv[++i];
  }
}

const Options::Spec& Options::spec(const std::string& name) const {
  return specs_.at(name);
}

bool Options::given(const std::string& name) const {
  return spec(name).given;
}

const std::string& Options::text(const std::string& name) const {
  return spec(name).value;
}

uint64_t Options::integer(const std::string& name, uint64_t lo, uint64_t hi) const {
  const std::string& v = text(name);
  uint64_t x = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  const std::string range = " from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (v.empty() || ec != std::errc() || end != v.data() + v.size())
    throw UsageError("--" + name + " must be a whole number" + range + ", got '" + v + "'");
  if (x < lo || x > hi) throw UsageError("--" + name + " must be" + range + ", got " + v);
  return x;
}

std::string Options::help() const {
  std::string out;
  for (const std::string& name : order_) {
    const Spec& s = spec(name);
    std::string left = "  --" + name + (s.takes_value ? " VALUE" : "");
    left.resize(std::max<std::size_t>(left.size() + 1, 24), ' ');
    out += left + s.help;
    if (s.takes_value && !s.value.empty()) out += " (default " + s.value + ")";
    out += "\n";
  }
  return out;
}

}  // namespace bvhlab::cli
