#include "args.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <deque>
#include <string>
#include <vector>

namespace bvhlab::bench {
namespace {

/* ExperimentArgs over this command line (argv[0] is the program); the words are kept for the
   rest of the test program, as a real argv lives for the whole run. */
ExperimentArgs args_of(const std::vector<std::string>& words) {
  static std::deque<std::vector<std::string>> kept;
  static std::deque<std::vector<char*>> argvs;
  kept.push_back({"bench_test"});
  kept.back().insert(kept.back().end(), words.begin(), words.end());
  std::vector<char*>& argv = argvs.emplace_back();
  for (std::string& w : kept.back()) argv.push_back(w.data());
  return ExperimentArgs(int(argv.size()), argv.data());
}

TEST(ExperimentArgs, TakesValuesAfterASpaceOrAnEqualsSign) {
  ExperimentArgs args = args_of({"--spheres", "10,20", "--builders=homework,sort"});
  EXPECT_EQ(args.integers("spheres", {1}), (std::vector<uint64_t>{10, 20}));
  EXPECT_EQ(args.words("builders", {"x"}), (std::vector<std::string>{"homework", "sort"}));
  EXPECT_EQ(args.integers("cutoffs", {8}), (std::vector<uint64_t>{8}));
  args.reject_unused();
}

TEST(ExperimentArgs, RecordsEveryFlagsValueDefaultsIncluded) {
  ExperimentArgs args = args_of({"--spheres=10,20", "--builders=a\"b"});
  args.integers("spheres", {1});
  args.words("slabs", {"williams", "smits"});
  args.words("builders", {"x"});
  args.integers("max_spheres", {UINT64_MAX});
  EXPECT_EQ(args.used_json(),
            R"({"spheres":["10","20"],"slabs":["williams","smits"],"builders":["a\"b"],)"
            R"("max_spheres":["18446744073709551615"]})");
}

TEST(ExperimentArgs, LeavesGoogleBenchmarksFlagsToIt) {
  ExperimentArgs args = args_of({"--benchmark_min_time=0.01", "--spheres=5"});
  EXPECT_EQ(args.integers("spheres", {1}), (std::vector<uint64_t>{5}));
  args.reject_unused();
}

TEST(ExperimentArgsDeathTest, RefusesAnUnknownFlagWithExitStatus2) {
  EXPECT_EXIT(
      {
        ExperimentArgs args = args_of({"--spheres=5", "--bogus=1"});
        args.integers("spheres", {1});
        args.reject_unused();
      },
      testing::ExitedWithCode(2), "unknown option '--bogus=1'");
}

TEST(ExperimentArgsDeathTest, RefusesAMissingValueABadNumberAndARepeat) {
  EXPECT_EXIT(args_of({"--spheres"}).integers("spheres", {1}), testing::ExitedWithCode(2),
              "option '--spheres' needs a value");
  // A flag declared later is a flag, not a value, even before it is declared.
  EXPECT_EXIT(args_of({"--spheres", "--builders=a"}).integers("spheres", {1}),
              testing::ExitedWithCode(2), "option '--spheres' needs a value");
  EXPECT_EXIT(args_of({"--spheres=0"}).integers("spheres", {1}), testing::ExitedWithCode(2),
              "'0' is not a whole number from 1");
  EXPECT_EXIT(
      {
        ExperimentArgs args = args_of({"--spheres=1", "--spheres", "2"});
        args.integers("spheres", {1});
        args.reject_unused();
      },
      testing::ExitedWithCode(2), "given twice");
}

TEST(ExperimentArgsDeathTest, OneNumberIsOneNumber) {
  EXPECT_EQ(args_of({"--spp=64"}).integer("spp", 4), 64u);
  EXPECT_EQ(args_of({}).integer("spp", 4), 4u);
  EXPECT_EXIT(args_of({"--spp=4,64"}).integer("spp", 4), testing::ExitedWithCode(2),
              "--spp takes one whole number, not 2");
}

TEST(ExperimentArgsDeathTest, RefusesAContextThatWouldStandInForTheRecordedOne) {
  EXPECT_EXIT(args_of({"--benchmark_context=bvhlab_args={}"}), testing::ExitedWithCode(2),
              "may not set bvhlab's own key bvhlab_args");
  EXPECT_EXIT(args_of({"--benchmark_context=note=1,bvhlab_experiment=x"}),
              testing::ExitedWithCode(2), "may not set bvhlab's own key bvhlab_experiment");
}

TEST(ExperimentArgs, TakesTheProfileAndOtherContextFromTheRunner) {
  ExperimentArgs args = args_of({"--benchmark_context=bvhlab_profile=quick,note=1"});
  args.reject_unused();
}

TEST(ExperimentArgsDeathTest, HelpWinsOverABadFlag) {
  EXPECT_EXIT(
      {
        ExperimentArgs args = args_of({"--bogus", "--spheres=x", "-h"});
        args.integers("spheres", {1});
        args.reject_unused();
      },
      testing::ExitedWithCode(0), "");
}

TEST(ExperimentArgsDeathTest, HelpListsTheFlagsAndOnlyTheExitCodesARunCanEndWith) {
  EXPECT_EXIT(
      {
        dup2(2, 1);  // the help goes to stdout; the matcher reads stderr
        ExperimentArgs args = args_of({"--help"});
        args.integers("spheres", {1});
        args.reject_unused();
      },
      testing::ExitedWithCode(0),
      "--spheres LIST.*Google Benchmark's flags:.*"
      "Exit status:\n  0  success\n  2  usage: [^\n]*\n  3  verification [^\n]*\n$");
}

TEST(ExperimentArgsDeathTest, VersionPrintsTheFlagsAndStops) {
  EXPECT_EXIT(args_of({"--version", "--bogus"}), testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace bvhlab::bench
