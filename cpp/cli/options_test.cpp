#include "cli/options.h"

#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace bvhlab::cli {
namespace {

using Request = Options::Request;

/* Options with a value --spheres (default 1), a value --out (no default) and a flag --quiet. */
std::unique_ptr<Options> declared() {
  auto o = std::make_unique<Options>("prog", "What prog does.");
  o->value("spheres", "1", "N", "number of spheres");
  o->value("out", "", "PATH", "image to write");
  o->flag("quiet", "say nothing");
  o->flag("version", "print the version");
  return o;
}

Request parse(Options& o, std::vector<std::string> words) {
  words.insert(words.begin(), "prog");
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  return o.parse(int(argv.size()), argv.data());
}

/* The message of the UsageError parsing `words` throws; "" if none. */
std::string refusal(const std::vector<std::string>& words) {
  const auto o = declared();
  try {
    parse(*o, words);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(Options, TakesValuesAfterASpaceOrAnEqualsSignAndKeepsDefaults) {
  const auto o = declared();
  EXPECT_EQ(parse(*o, {"--spheres", "10", "--out=a.png", "--quiet"}), Request::run);
  EXPECT_EQ(o->integer("spheres", 1, 100), 10u);
  EXPECT_EQ(o->text("out"), "a.png");
  EXPECT_TRUE(o->given("quiet") && o->given("out"));
  const auto d = declared();
  EXPECT_EQ(parse(*d, {}), Request::run);
  EXPECT_FALSE(d->given("spheres") || d->given("quiet"));
  EXPECT_EQ(d->text("spheres"), "1");
}

TEST(Options, HelpWinsOverEverythingThenTheVersion) {
  for (const std::vector<std::string>& words : {std::vector<std::string>{"-h"},
                                                {"--bogus", "--help"},
                                                {"--spheres", "-h"},
                                                {"stray", "--version", "-h"}}) {
    const auto o = declared();
    EXPECT_EQ(parse(*o, words), Request::help) << words.front();
  }
  const auto o = declared();
  EXPECT_EQ(parse(*o, {"--bogus", "--version"}), Request::version);
}

TEST(Options, RefusesEachProblemInOneLine) {
  EXPECT_EQ(refusal({"--spheres"}), "option '--spheres' needs a value");
  EXPECT_EQ(refusal({"--spheres", "--quiet"}), "option '--spheres' needs a value");
  EXPECT_EQ(refusal({"--spheres="}), "option '--spheres' needs a value");
  EXPECT_EQ(refusal({"--quiet=1"}), "option '--quiet' takes no value");
  EXPECT_EQ(refusal({"--bogus=1"}), "unknown option '--bogus=1' (see --help)");
  EXPECT_EQ(refusal({"stray"}), "unexpected argument 'stray'");
  EXPECT_EQ(refusal({"--spheres", "1", "--spheres=2"}), "option '--spheres' given twice");
  EXPECT_EQ(refusal({"--quiet", "--quiet"}), "option '--quiet' given twice");
  for (const std::vector<std::string>& words :
       {std::vector<std::string>{"--spheres"}, {"--bogus"}, {"--spheres=1", "--spheres=2"}})
    EXPECT_EQ(refusal(words).find('\n'), std::string::npos);
}

TEST(Options, AValueThatNamesNoOptionIsTakenWhenEveryOptionIsDeclared) {
  const auto o = declared();
  EXPECT_EQ(parse(*o, {"--out", "--odd-name.png"}), Request::run);
  EXPECT_EQ(o->text("out"), "--odd-name.png");
}

TEST(Options, IntegersAreCheckedAgainstTheirRange) {
  const auto integer_refusal = [](const std::string& value) -> std::string {
    const auto o = declared();
    parse(*o, {"--spheres", value});
    try {
      o->integer("spheres", 1, 100);
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(integer_refusal("0"), "--spheres must be from 1 to 100, got 0");
  EXPECT_EQ(integer_refusal("-3"), "--spheres must be a whole number from 1 to 100, got '-3'");
  EXPECT_EQ(integer_refusal("1e2"), "--spheres must be a whole number from 1 to 100, got '1e2'");
  EXPECT_EQ(integer_refusal("100"), "");
}

// Options declared as they are read: each parse takes what is declared so far and leaves the
// rest for the end, where what no declaration took is refused.
TEST(Options, DeclaredAsReadLeavesTheRestForTheEnd) {
  Options o("prog", "");
  const std::vector<std::string> words{"--a", "1", "--b=2", "--c=3"};
  o.value("a", "", "LIST", "first");
  o.parse_declared(words);
  EXPECT_EQ(o.text("a"), "1");
  o.value("b", "", "LIST", "second");
  o.parse_declared(words);
  EXPECT_EQ(o.text("a"), "1");
  EXPECT_EQ(o.text("b"), "2");
  try {
    o.refuse_rest();
    ADD_FAILURE() << "--c was taken";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "unknown option '--c=3' (see --help)");
  }
  o.value("c", "", "LIST", "third");
  o.parse_declared(words);
  EXPECT_NO_THROW(o.refuse_rest());
}

TEST(Options, DeclaredAsReadAWordStartingWithDashesIsNeverAValue) {
  Options o("prog", "");
  o.value("a", "", "LIST", "first");
  try {
    o.parse_declared({"--a", "--later=1"});
    ADD_FAILURE() << "--later=1 was taken as --a's value";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "option '--a' needs a value");
  }
}

TEST(Options, DeclaredAsReadARepeatIsRefusedAtTheEnd) {
  Options o("prog", "");
  o.value("a", "", "LIST", "first");
  o.parse_declared({"--a=1", "--a", "2"});
  EXPECT_EQ(o.text("a"), "2");
  EXPECT_THROW(o.refuse_rest(), UsageError);
}

TEST(Options, HelpIsWrappedAt80ColumnsAndNamesEveryOption) {
  const auto o = declared();
  o->value("long-option-name", "a-long-default", "NAME",
           "a description long enough to need more than one line in the help's right-hand column, "
           "so that it has to be wrapped");
  o->footer(kExitCodesHelp);
  const std::string help = o->help();
  std::istringstream in(help);
  for (std::string line; std::getline(in, line);) EXPECT_LE(line.size(), 80u) << line;
  for (const char* name : {"-h,--help", "--spheres N", "--out PATH", "--quiet", "--version",
                           "--long-option-name NAME", "Exit status:"})
    EXPECT_NE(help.find(name), std::string::npos) << name;
  EXPECT_EQ(help.find("What prog does."), 0u);
}

}  // namespace
}  // namespace bvhlab::cli
