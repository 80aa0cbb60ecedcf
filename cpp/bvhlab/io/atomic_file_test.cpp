#include "bvhlab/io/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "bvhlab/testing/scratch_dir.h"

namespace bvhlab {
namespace {

using test::read_text;
using test::ScratchDir;
using test::write_text;

/* An encoder that writes `text`. */
std::function<void(FileSink&)> writes(const std::string& text) {
  return [text](FileSink& sink) { sink.pwrite(text.data(), text.size(), 0); };
}

/* The message of the OutputError `fn` throws, "" if none. */
std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputFiles, CommitsEveryOutputAndLeavesNoTemporary) {
  const ScratchDir dir;
  write_text(dir / "a.png", "old a");
  OutputFiles files({{"--out", dir / "a.png"}, {"--heatmap", dir / "b.png"}});
  files.write(0, writes("new a"));
  files.write(1, writes("new b"));
  EXPECT_EQ(read_text(dir / "a.png"), "old a");  // nothing replaced before commit
  EXPECT_EQ(dir.names().size(), 3u);             // the old file and two temporaries
  files.commit();
  EXPECT_EQ(read_text(dir / "a.png"), "new a");
  EXPECT_EQ(read_text(dir / "b.png"), "new b");
  EXPECT_EQ(dir.names(), (std::set<std::string>{"a.png", "b.png"}));
}

// One failure, and nothing is replaced: the first output's temporary goes with the second's.
TEST(OutputFiles, AFailedWriteRemovesEveryTemporaryAndReplacesNothing) {
  const ScratchDir dir;
  write_text(dir / "a.png", "old a");
  write_text(dir / "b.png", "old b");
  OutputFiles files({{"--out", dir / "a.png"}, {"--heatmap", dir / "b.png"}});
  files.write(0, writes("new a"));
  const std::string error = error_of(
      [&] { files.write(1, [](FileSink&) { throw std::runtime_error("the encoder failed"); }); });
  EXPECT_EQ(error, "--heatmap " + (dir / "b.png").string() + ": the encoder failed");
  EXPECT_NE(error_of([&] { files.commit(); }), "");
  EXPECT_EQ(read_text(dir / "a.png"), "old a");
  EXPECT_EQ(read_text(dir / "b.png"), "old b");
  EXPECT_EQ(dir.names(), (std::set<std::string>{"a.png", "b.png"}));
}

TEST(OutputFiles, AnEncoderThatWritesNothingFails) {
  const ScratchDir dir;
  OutputFiles files({{"--out", dir / "a.png"}});
  EXPECT_NE(error_of([&] { files.write(0, [](FileSink&) {}); }).find("nothing was written"),
            std::string::npos);
  EXPECT_TRUE(dir.names().empty());
}

TEST(OutputFiles, DestroyedBeforeCommitLeavesTheTargetsAsTheyWere) {
  const ScratchDir dir;
  write_text(dir / "a.png", "old a");
  {
    OutputFiles files({{"--out", dir / "a.png"}});
    files.write(0, writes("new a"));
  }
  EXPECT_EQ(read_text(dir / "a.png"), "old a");
  EXPECT_EQ(dir.names(), std::set<std::string>{"a.png"});
}

// A full disk, as a file-size limit makes it: every write is checked to the end.
TEST(OutputFiles, AWritePastWhatTheDiskTakesFailsAndKeepsTheOldFile) {
  const ScratchDir dir;
  write_text(dir / "a.png", "old a");
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{1000, 1000};
    setrlimit(RLIMIT_FSIZE, &limit);
    OutputFiles files({{"--out", dir / "a.png"}});
    const std::string error = error_of([&] { files.write(0, writes(std::string(4096, 'x'))); });
    _exit(error == "--out " + (dir / "a.png").string() + ": cannot write: File too large" ? 0 : 1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_EQ(read_text(dir / "a.png"), "old a");
  EXPECT_EQ(dir.names(), std::set<std::string>{"a.png"});
}

// A rename that fails undoes those before it: all outputs or none.
TEST(OutputFiles, AFailedRenameUndoesTheEarlierOnes) {
  const ScratchDir dir;
  write_text(dir / "a.png", "old a");
  write_text(dir / "b.png", "old b");
  OutputFiles files({{"--out", dir / "a.png"}, {"--heatmap", dir / "b.png"}, {"--x", dir / "c"}});
  files.write(0, writes("new a"));
  files.write(1, writes("new b"));
  files.write(2, writes("new c"));
  unlink(temp_path_for(dir / "b.png", getpid()).c_str());  // the second rename must fail
  const std::string error = error_of([&] { files.commit(); });
  EXPECT_NE(error.find("--heatmap " + (dir / "b.png").string() + ": cannot replace it"),
            std::string::npos);
  EXPECT_NE(error.find("(nothing was replaced)"), std::string::npos);
  EXPECT_EQ(read_text(dir / "a.png"), "old a");
  EXPECT_EQ(read_text(dir / "b.png"), "old b");
  EXPECT_EQ(dir.names(), (std::set<std::string>{"a.png", "b.png"}));
}

TEST(OutputFiles, KeepsTheModeOfTheFileItReplaces) {
  const ScratchDir dir;
  write_text(dir / "a.png", "old a");
  chmod((dir / "a.png").c_str(), 0640);
  OutputFiles files({{"--out", dir / "a.png"}});
  files.write(0, writes("new a"));
  files.commit();
  struct stat st = {};
  ASSERT_EQ(stat((dir / "a.png").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(OutputFiles, RemovesTheStaleTemporariesOfItsTargets) {
  const ScratchDir dir;
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  write_text(temp_path_for(dir / "a.png", dead), "left by a killed run");
  const OutputFiles files({{"--out", dir / "a.png"}});
  EXPECT_TRUE(dir.names().empty());
}

/* check_outputs' message for these outputs, and whether it is a usage error. */
std::pair<std::string, bool> check(const std::vector<OutputRequest>& outputs) {
  try {
    check_outputs(outputs);
  } catch (const OutputError& e) {
    return {e.what(), e.usage};
  }
  return {"", false};
}

TEST(CheckOutputs, RefusesWhatCannotBeWrittenAsAnIoProblem) {
  const ScratchDir dir;
  std::filesystem::create_directory(dir / "sub");
  const auto missing = dir / "missing" / "r.png";
  EXPECT_EQ(check({{"--out", missing}}),
            std::pair("--out " + missing.string() + ": directory " + (dir / "missing").string() +
                          " does not exist or is not writable",
                      false));
  EXPECT_EQ(check({{"--out", dir / "sub"}}),
            std::pair("--out " + (dir / "sub").string() + ": is a directory", false));
  EXPECT_EQ(check({{"--out", "/dev/null"}}),
            std::pair(std::string("--out /dev/null: is not a regular file"), false));
  EXPECT_EQ(check({{"--out", dir.path() / ""}}).first,
            "--out " + (dir.path() / "").string() + ": names a directory, not a file");
  EXPECT_NE(check({{"--out", dir / std::string(250, 'x')}}).first.find("too long"),
            std::string::npos);
  EXPECT_EQ(check({{"--out", dir / "r.png"}, {"--heatmap", dir / "h.png"}}).first, "");
}

// However it is spelled: the same file is refused before any work as a bad request.
TEST(CheckOutputs, RefusesTwoOutputsNamingOneFile) {
  const ScratchDir dir;
  std::filesystem::create_directory(dir / "sub");
  write_text(dir / "real.png", "x");
  std::filesystem::create_symlink(dir / "real.png", dir / "link.png");
  std::filesystem::create_hard_link(dir / "real.png", dir / "hard.png");
  const auto r = dir / "r.png";
  for (const auto& other : {r, dir / "." / "r.png", dir / "sub" / ".." / "r.png"}) {
    const auto [message, usage] = check({{"--out", r}, {"--heatmap", other}});
    EXPECT_EQ(message,
              "--heatmap " + other.string() + " names the same file as --out " + r.string());
    EXPECT_TRUE(usage);
  }
  EXPECT_TRUE(check({{"--out", dir / "real.png"}, {"--heatmap", dir / "link.png"}}).second);
  EXPECT_TRUE(check({{"--out", dir / "real.png"}, {"--heatmap", dir / "hard.png"}}).second);
  EXPECT_TRUE(check({{"--out", ""}}).second);
}

}  // namespace
}  // namespace bvhlab
