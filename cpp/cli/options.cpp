#include "cli/options.h"

#include <charconv>
#include <string_view>

#include "cli/help_formatter.h"

namespace bvhlab::cli {

namespace {

/* The option a command-line word names: "--spheres=10" and "--spheres" are "spheres". */
std::string option_name(std::string_view arg) {
  if (!arg.starts_with("--")) return "";
  arg.remove_prefix(2);
  return std::string(arg.substr(0, arg.find('=')));
}

}  // namespace

Options::Options(const std::string& program, const std::string& description)
    : app_(description, program) {
  use_wrapped_help(app_);
  app_.set_help_flag();  // -h/--help is found before parsing, so that it wins: a plain flag
  app_.allow_extras();   // reported as this class words them
  const std::string help = "print this help and stop";
  options_["help"] = app_.add_flag("-h,--help", help);
}

void Options::value(const std::string& name, const std::string& fallback,
                    const std::string& value_name, const std::string& help) {
  std::string& slot = values_[name];
  slot = fallback;
  const std::string described = fallback.empty() ? help : help + " (default " + fallback + ")";
  CLI::Option* opt = app_.add_option("--" + name, slot, described);
  opt->type_name(value_name)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  options_[name] = opt;
}

void Options::flag(const std::string& name, const std::string& help) {
  CLI::Option* opt = app_.add_flag("--" + name, help);
  opt->disable_flag_override();
  options_[name] = opt;
}

void Options::footer(const std::string& text) {
  app_.footer(text);
}

Options::Request Options::requested(const std::vector<std::string>& words) {
  for (const std::string& word : words)
    if (word == "-h" || word == "--help") return Request::help;
  for (const std::string& word : words)
    if (word == "--version") return Request::version;
  return Request::run;
}

Options::Request Options::parse(int argc, const char* const* argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (const Request request = requested(words); request != Request::run) return request;
  check_values(words, false);
  parse_words(words);
  refuse_rest();
  return Request::run;
}

void Options::parse_declared(const std::vector<std::string>& words) {
  check_values(words, true);
  parse_words(words);
}

void Options::check_values(const std::vector<std::string>& words, bool later) const {
  const auto is_option = [&](const std::string& word) {
    return later ? word.starts_with("--") : options_.contains(option_name(word));
  };
  // CLI11 takes the word after an option as its value whatever it is; a value that is an
  // option means the value was left out.
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string name = option_name(words[i]);
    const bool joined = words[i].find('=') != std::string::npos;
    if (!values_.contains(name)) {
      if (joined && options_.contains(name))
        throw UsageError("option '--" + name + "' takes no value");
      continue;
    }
    if (joined ? words[i].ends_with("=") : i + 1 == words.size() || is_option(words[i + 1]))
      throw UsageError("option '--" + name + "' needs a value");
  }
}

void Options::parse_words(const std::vector<std::string>& words) {
  std::vector<const char*> argv{app_.get_name().c_str()};
  for (const std::string& word : words) argv.push_back(word.c_str());
  try {
    app_.parse(int(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    throw UsageError(std::string(e.what()) + " (see --help)");
  }
}

void Options::refuse_rest() const {
  for (const std::string& extra : app_.remaining()) {
    if (extra.starts_with("-")) throw UsageError("unknown option '" + extra + "' (see --help)");
    throw UsageError("unexpected argument '" + extra + "'");
  }
  for (const auto& [name, opt] : options_)
    if (opt->count() > 1) throw UsageError("option '--" + name + "' given twice");
}

bool Options::given(const std::string& name) const {
  return options_.at(name)->count() > 0;
}

const std::string& Options::text(const std::string& name) const {
  return values_.at(name);
}

std::string comma_list(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

std::optional<uint64_t> whole_number(std::string_view text) {
  uint64_t x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return x;
}

uint64_t Options::integer(const std::string& name, uint64_t lo, uint64_t hi) const {
  const std::string& v = text(name);
  const std::optional<uint64_t> x = whole_number(v);
  const std::string range = " from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (!x) throw UsageError("--" + name + " must be a whole number" + range + ", got '" + v + "'");
  if (*x < lo || *x > hi) throw UsageError("--" + name + " must be" + range + ", got " + v);
  return *x;
}

std::string Options::help() const {
  return app_.help();
}

}  // namespace bvhlab::cli
