#include "bvhlab/io/tuned.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "bvhlab/homework/partition.h"
#include "bvhlab/testing/scratch_dir.h"

namespace bvhlab {
namespace {

using test::ScratchDir;
using test::write_text;

/* The message tuned_cutoff throws for a file holding `text`, "" if it throws none. */
std::string error_for(const ScratchDir& dir, const std::string& text) {
  const auto path = dir / "tuned.json";
  write_text(path, text);
  try {
    tuned_cutoff(path, kMaxCutoff);
  } catch (const TunedFileError& e) {
    EXPECT_FALSE(e.unreadable);
    return e.what();
  }
  return "";
}

TEST(Tuned, NoFileIsNoTuning) {
  const ScratchDir dir;
  EXPECT_EQ(tuned_cutoff(dir / "tuned.json", kMaxCutoff), std::nullopt);
  EXPECT_EQ(tuned_cutoff(dir / "no" / "such" / "tuned.json", kMaxCutoff), std::nullopt);
}

// The file as `make tune-cutoff` writes it: the top-level "cutoff", not the first one written.
TEST(Tuned, ReadsTheTopLevelCutoff) {
  const ScratchDir dir;
  const auto path = dir / "tuned.json";
  write_text(path, R"({"bvhlab_schema": "1", "kind": "tuned_cutoff",
                       "evidence": [{"cutoff": 1}, {"cutoff": 2}], "cutoff": 24})");
  const auto tuned = tuned_cutoff(path, kMaxCutoff);
  ASSERT_TRUE(tuned.has_value());
  EXPECT_EQ(tuned->cutoff, 24u);
  EXPECT_EQ(tuned->source, path);
  write_text(path, R"({"cutoff": 1024})");
  EXPECT_EQ(tuned_cutoff(path, kMaxCutoff)->cutoff, 1024u);
  write_text(path, R"({"cutoff": 1})");
  EXPECT_EQ(tuned_cutoff(path, kMaxCutoff)->cutoff, 1u);
}

// The range --cutoff takes, 1 to kMaxCutoff; 0 and what does not fit are refused, not ignored.
TEST(Tuned, RefusesACutoffOutOfRangeNamingTheFileAndTheField) {
  const ScratchDir dir;
  const std::string file = "tuned file " + (dir / "tuned.json").string() + ": ";
  const std::string range = "field 'cutoff' must be a whole number from 1 to 1024, got ";
  EXPECT_EQ(error_for(dir, R"({"cutoff": 0})"), file + range + "0");
  EXPECT_EQ(error_for(dir, R"({"cutoff": 1025})"), file + range + "1025");
  EXPECT_EQ(error_for(dir, R"({"cutoff": 99999999999999999999})"),
            file + range + "99999999999999999999");
  EXPECT_EQ(error_for(dir, R"({"cutoff": -3})"), file + range + "-3");
  EXPECT_EQ(error_for(dir, R"({"cutoff": 16.5})"), file + range + "16.5");
  EXPECT_EQ(error_for(dir, R"({"cutoff": "16"})"), file + range + "\"16\"");
  EXPECT_EQ(error_for(dir, R"({"cutoff": null})"), file + range + "null");
}

TEST(Tuned, RefusesAFileThatIsNotATunedObject) {
  const ScratchDir dir;
  const std::string file = "tuned file " + (dir / "tuned.json").string() + ": ";
  EXPECT_EQ(error_for(dir, R"({"kind": "tuned_cutoff"})"), file + "field 'cutoff' is missing");
  EXPECT_EQ(error_for(dir, "[16]"), file + "must hold a JSON object, not an array");
  EXPECT_EQ(error_for(dir, "{\"cutoff\": 16,\n"),
            file + "not valid JSON: line 2 column 1: expected a key in quotes");
  EXPECT_EQ(error_for(dir, ""), file + "not valid JSON: line 1 column 1: unexpected end of text");
  for (const std::string text : {"{\"cutoff\": 0}", "{\"cutoff\": 16,\n\n}", "[\n"})
    EXPECT_EQ(error_for(dir, text).find('\n'), std::string::npos) << "one line: " << text;
}

TEST(Tuned, ADirectoryIsUnreadable) {
  const ScratchDir dir;
  try {
    tuned_cutoff(dir.path(), kMaxCutoff);
    FAIL() << "a directory was read as a tuned file";
  } catch (const TunedFileError& e) {
    EXPECT_TRUE(e.unreadable);
    EXPECT_NE(std::string(e.what()).find(dir.path().string()), std::string::npos);
  }
}

TEST(Tuned, TheEnvironmentNamesTheFile) {
  const char* before = std::getenv("BVHLAB_TUNED");
  const std::string saved = before ? before : "";
  setenv("BVHLAB_TUNED", "/some/where/tuned.json", 1);
  EXPECT_EQ(tuned_path(), "/some/where/tuned.json");
  setenv("BVHLAB_TUNED", "", 1);  // empty is unset: the source tree's file for this host
  EXPECT_EQ(tuned_path().filename(), "tuned.json");
  EXPECT_NE(tuned_path(), "");
  if (before) {
    setenv("BVHLAB_TUNED", saved.c_str(), 1);
  } else {
    unsetenv("BVHLAB_TUNED");
  }
}

}  // namespace
}  // namespace bvhlab
