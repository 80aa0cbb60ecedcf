#include "args.h"

#include <benchmark/benchmark.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "cli/exit_code.h"
#include "cli/help_formatter.h"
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

constexpr const char* kExitCodes =
    "Exit status:\n"
    "  0  success\n"
    "  2  usage: a bad flag or value (nothing was timed)\n"
    "  3  verification failure: a variant's image disagreed with its reference\n";

}  // namespace

void usage_error(const std::string& message) {
  std::fprintf(stderr, "bvhlab bench: %s\n", message.c_str());
  std::exit(int(cli::ExitCode::usage));
}

ExperimentArgs::ExperimentArgs(int argc, char** argv) {
  const std::string program = std::filesystem::path(argv[0]).filename().string();
  bool version = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    help_ = help_ || arg == "-h" || arg == "--help";
    version = version || arg == "--version";
  }
  if (version && !help_) {
    std::printf("%s (bvhlab %s)\ncommit %s (the source tree's, as the results record it)\n"
                "compiler: %s\nflags: %s\n",
                program.c_str(), BVHLAB_VERSION, git_commit().c_str(), compiler().c_str(),
                compiler_flags().c_str());
    std::exit(0);
  }
  // Google Benchmark would answer --help itself, without the experiment's flags.
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i)
    if (std::string_view(argv[i]) != "--help" && std::string_view(argv[i]) != "-h")
      rest.push_back(argv[i]);
  int rest_count = int(rest.size());
  benchmark::Initialize(&rest_count, rest.data());
  args_.assign(rest.begin(), rest.begin() + rest_count);

  app_.name(program);
  app_.description(program + ": the experiment's own flags, each a comma-separated list; " +
                   "Google Benchmark's (--benchmark_NAME=VALUE) are listed after them.");
  cli::use_wrapped_help(app_);
  app_.set_help_flag();  // found above, so that it wins over everything else
  app_.allow_extras();   // refused by reject_unused, once every flag is declared
  const std::string help = "print this help and stop";
  const std::string version_help = "print the version, commit, compiler and flags, and stop";
  app_.add_flag("-h,--help", help);
  app_.add_flag("--version", version_help);
}

const std::string& ExperimentArgs::declare(const std::string& name, const std::string& help) {
  std::string& slot = given_[name];
  app_.add_option("--" + name, slot, help)
      ->type_name("LIST")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  if (!help_) parse();
  return slot;
}

void ExperimentArgs::parse() {
  // CLI11 takes the word after a flag as its value whatever it is; a list never starts "--".
  for (std::size_t i = 1; i < args_.size(); ++i) {
    const std::string name = args_[i].substr(0, args_[i].find('='));
    if (!app_.get_option_no_throw(name) || name == "--version" || args_[i].size() > name.size())
      continue;
    if (i + 1 == args_.size() || args_[i + 1].starts_with("--"))
      usage_error("flag " + name + " needs a value");
  }
  std::vector<const char*> argv;
  for (const std::string& arg : args_) argv.push_back(arg.c_str());
  try {
    app_.parse(int(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    usage_error(std::string(e.what()) + " (see --help)");
  }
}

std::vector<uint64_t> ExperimentArgs::integers(const std::string& name,
                                               std::vector<uint64_t> fallback, uint64_t lo,
                                               uint64_t hi) {
  std::vector<std::string> shown;
  for (uint64_t x : fallback) shown.push_back(x == UINT64_MAX ? "no limit" : std::to_string(x));
  const std::string& text =
      declare(name, "whole numbers from " + std::to_string(lo) + " to " +
                        (hi == UINT64_MAX ? std::string("any") : std::to_string(hi)) +
                        " (default " + joined(shown) + ")");
  if (!app_.get_option("--" + name)->count()) return fallback;
  std::vector<uint64_t> out;
  for (const std::string& item : split(text)) {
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
  const std::string& text = declare(name, "names (default " + joined(fallback) + ")");
  if (!app_.get_option("--" + name)->count()) return fallback;
  std::vector<std::string> out = split(text);
  for (const std::string& item : out)
    if (item.empty()) usage_error("--" + name + " has an empty item");
  if (out.empty()) usage_error("--" + name + " is empty");
  return out;
}

void ExperimentArgs::reject_unused() {
  if (help_) {
    std::fputs(app_.help().c_str(), stdout);
    std::fputs("\nGoogle Benchmark's flags:\n", stdout);
    benchmark::PrintDefaultHelp();
    std::printf("\n%s", kExitCodes);
    std::exit(0);
  }
  parse();
  for (const std::string& extra : app_.remaining())
    usage_error("unknown flag '" + extra + "' for this experiment (see --help)");
  for (const auto& [name, text] : given_)
    if (app_.get_option("--" + name)->count() > 1) usage_error("flag --" + name + " given twice");
}

}  // namespace bvhlab::bench
