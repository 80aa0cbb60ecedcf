#include "cli/exit_code.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace bvhlab::cli {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(ExitCodesHelp, ListsTheCodesAskedForInTheirOrder) {
  const std::vector<std::string> lines =
      lines_of(exit_codes_help({ExitCode::success, ExitCode::usage, ExitCode::verification}));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "Exit status:");
  EXPECT_EQ(lines[1], "  0  success");
  EXPECT_EQ(lines[2], "  2  " + std::string(exit_code_meaning(ExitCode::usage)));
  EXPECT_EQ(lines[3], "  3  " + std::string(exit_code_meaning(ExitCode::verification)));
}

TEST(ExitCodesHelp, EveryCodeHasItsOwnMeaningAndTheFullListHasThemAll) {
  const std::vector<std::string> lines = lines_of(kExitCodesHelp);
  ASSERT_EQ(lines.size(), 7u);
  for (int code = 0; code <= 5; ++code) {
    const std::string_view meaning = exit_code_meaning(ExitCode(code));
    EXPECT_FALSE(meaning.empty()) << code;
    EXPECT_EQ(lines[code + 1], "  " + std::to_string(code) + "  " + std::string(meaning));
    for (int other = 0; other < code; ++other)
      EXPECT_NE(meaning, exit_code_meaning(ExitCode(other))) << code << " and " << other;
  }
}

}  // namespace
}  // namespace bvhlab::cli
