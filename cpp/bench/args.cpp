#include "args.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "bvhlab/io/json.h"
#include "cli/exit_code.h"
#include "context.h"

namespace bvhlab::bench {

namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ",") + item;
  return out;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  if (!text.empty() && text.back() == ',') items.emplace_back();
  return items;
}

std::string program_of(const char* argv0) {
  return std::filesystem::path(argv0).filename().string();
}

/* fn(), its UsageError the end of the run. */
template <class Fn>
void or_exit(Fn&& fn) {
  try {
    fn();
  } catch (const cli::UsageError& e) {
    usage_error(e.what());
  }
}

}  // namespace

void usage_error(const std::string& message) {
  std::fprintf(stderr, "bvhlab bench: %s\n", message.c_str());
  std::exit(int(cli::ExitCode::usage));
}

ExperimentArgs::ExperimentArgs(int argc, char** argv)
    : options_(program_of(argv[0]),
               program_of(argv[0]) + ": the experiment's own flags, each a comma-separated " +
                   "list; Google Benchmark's (--benchmark_NAME=VALUE) are listed after them.") {
  const std::string program = program_of(argv[0]);
  const cli::Options::Request request =
      cli::Options::requested(std::vector<std::string>(argv + 1, argv + argc));
  help_ = request == cli::Options::Request::help;
  if (request == cli::Options::Request::version) {
    std::printf(
        "%s (bvhlab %s)\ncommit %s (the source tree's, as the results record it)\n"
        "compiler: %s\nflags: %s\n",
        program.c_str(), BVHLAB_VERSION, git_commit().c_str(), compiler().c_str(),
        compiler_flags().c_str());
    std::exit(0);
  }
  // The results' own keys (bvhlab_args, bvhlab_experiment, ...) say what was run; Google
  // Benchmark would let a --benchmark_context=bvhlab_...=... given first stand in their place.
  // Only the profile is the runner's to say.
  constexpr std::string_view kContext = "--benchmark_context=";
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (!arg.starts_with(kContext)) continue;
    for (const std::string& pair : split(std::string(arg.substr(kContext.size())))) {
      const std::string key = pair.substr(0, pair.find('='));
      if (key.starts_with("bvhlab_") && key != "bvhlab_profile")
        usage_error("--benchmark_context may not set bvhlab's own key " + key);
    }
  }
  // Google Benchmark would answer --help itself, without the experiment's flags.
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i)
    if (std::string_view(argv[i]) != "--help" && std::string_view(argv[i]) != "-h")
      rest.push_back(argv[i]);
  int rest_count = int(rest.size());
  benchmark::Initialize(&rest_count, rest.data());
  args_.assign(rest.begin() + 1, rest.begin() + rest_count);
  options_.flag("version", "print the version, commit, compiler and flags, and stop");
}

const std::string& ExperimentArgs::declare(const std::string& name, const std::string& help,
                                           const std::string& value_name) {
  options_.value(name, "", value_name, help);
  if (!help_) or_exit([&] { options_.parse_declared(args_); });
  return options_.text(name);
}

std::vector<uint64_t> ExperimentArgs::integers(const std::string& name,
                                               std::vector<uint64_t> fallback, uint64_t lo,
                                               uint64_t hi) {
  return read_integers(name, std::move(fallback), lo, hi, false);
}

std::vector<uint64_t> ExperimentArgs::read_integers(const std::string& name,
                                                    std::vector<uint64_t> fallback, uint64_t lo,
                                                    uint64_t hi, bool one) {
  std::vector<std::string> shown;
  for (uint64_t x : fallback) shown.push_back(x == UINT64_MAX ? "no limit" : std::to_string(x));
  const std::string& text =
      declare(name,
              (one ? "a whole number from " : "whole numbers from ") + std::to_string(lo) + " to " +
                  (hi == UINT64_MAX ? std::string("any") : std::to_string(hi)) + " (default " +
                  joined(shown) + ")",
              one ? "N" : "LIST");
  std::vector<std::string>& used = used_.emplace_back(name, std::vector<std::string>{}).second;
  if (!options_.given(name)) {
    for (uint64_t x : fallback) used.push_back(std::to_string(x));
    return fallback;
  }
  std::vector<uint64_t> out;
  for (const std::string& item : split(text)) {
    const std::optional<uint64_t> x = cli::whole_number(item);
    if (!x || *x < lo || *x > hi)
      usage_error("--" + name + ": '" + item + "' is not a whole number from " +
                  std::to_string(lo) + " to " + std::to_string(hi));
    out.push_back(*x);
  }
  if (out.empty()) usage_error("--" + name + " is empty");
  for (uint64_t x : out) used.push_back(std::to_string(x));
  return out;
}

uint64_t ExperimentArgs::integer(const std::string& name, uint64_t fallback, uint64_t lo,
                                 uint64_t hi) {
  const std::vector<uint64_t> values = read_integers(name, {fallback}, lo, hi, true);
  if (values.size() != 1)
    usage_error("--" + name + " takes one whole number, not " + std::to_string(values.size()));
  return values.front();
}

std::vector<std::string> ExperimentArgs::words(const std::string& name,
                                               std::vector<std::string> fallback) {
  const std::string& text = declare(name, "names (default " + joined(fallback) + ")");
  if (!options_.given(name)) {
    used_.emplace_back(name, fallback);
    return fallback;
  }
  std::vector<std::string> out = split(text);
  for (const std::string& item : out)
    if (item.empty()) usage_error("--" + name + " has an empty item");
  if (out.empty()) usage_error("--" + name + " is empty");
  used_.emplace_back(name, out);
  return out;
}

std::string ExperimentArgs::used_json() const {
  const auto quoted = JsonObject::quoted;
  std::string out = "{";
  for (const auto& [name, values] : used_) {
    if (out.size() > 1) out += ',';
    out += quoted(name);
    out += ":[";
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i > 0) out += ',';
      out += quoted(values[i]);
    }
    out += ']';
  }
  return out + "}";
}

void ExperimentArgs::reject_unused() {
  if (help_) {
    std::fputs(options_.help().c_str(), stdout);
    std::fputs("\nGoogle Benchmark's flags:\n", stdout);
    benchmark::PrintDefaultHelp();
    // What a run can end with: a bad flag before anything is timed, or a variant whose image
    // disagrees with its reference.
    const std::string codes = cli::exit_codes_help(
        {cli::ExitCode::success, cli::ExitCode::usage, cli::ExitCode::verification});
    std::printf("\n%s", codes.c_str());
    std::exit(0);
  }
  or_exit([&] {
    options_.parse_declared(args_);
    options_.refuse_rest();
  });
  benchmark::AddCustomContext("bvhlab_args", used_json());
}

}  // namespace bvhlab::bench
