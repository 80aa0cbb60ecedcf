#include "bvhlab/io/temp_files.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>
#include <string>

#include "bvhlab/testing/scratch_dir.h"

namespace bvhlab {
namespace {

using test::ScratchDir;
using test::write_text;

/* Runs `child` in a forked process and returns its wait status. */
int in_child(const std::function<int()>& child) {
  const pid_t pid = fork();
  if (pid == 0) _exit(child());
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

/* A pid no process has now: a child's that has been reaped. */
pid_t dead_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

TEST(TempFiles, NamesTheTemporaryBesideItsTarget) {
  EXPECT_EQ(temp_path_for("/a/b/r.png", 42), "/a/b/.r.png.bvhlab-tmp.42");
  EXPECT_EQ(temp_path_for("r.png", 7), ".r.png.bvhlab-tmp.7");
}

TEST(TempFiles, RecognisesOnlyItsOwnPattern) {
  EXPECT_EQ(temp_owner(".r.png.bvhlab-tmp.42", "r.png"), 42);
  for (const char* name : {".r.png.bvhlab-tmp.", ".r.png.bvhlab-tmp.4x", "r.png.bvhlab-tmp.42",
                           ".h.png.bvhlab-tmp.42", ".r.png.bvhlab-tmp.-1", ".r.png.bvhlab-tmp.0",
                           ".r.png.x.bvhlab-tmp.42", ".r.png.bvhlab-tmp.99999999999", "r.png"})
    EXPECT_EQ(temp_owner(name, "r.png"), std::nullopt) << name;
  EXPECT_EQ(temp_owner(".r.png.bvhlab-tmp.42", ""), std::nullopt);
}

// Only a dead process's temporaries go: a live one may still be writing its own.
TEST(TempFiles, RemovesStaleTemporariesOfDeadProcessesOnly) {
  const ScratchDir dir;
  const auto target = dir / "r.png";
  const pid_t dead = dead_pid();
  write_text(temp_path_for(target, dead), "stale");
  write_text(temp_path_for(target, getppid()), "a live process's");
  write_text(temp_path_for(target, getpid()), "this process's");
  write_text(temp_path_for(dir / "h.png", dead), "another target's");
  write_text(target, "the target");
  EXPECT_EQ(remove_stale_temps(target), 1u);
  const std::string removed = temp_path_for(target, dead).filename().string();
  EXPECT_FALSE(dir.names().contains(removed));
  EXPECT_EQ(dir.names().size(), 4u);
  EXPECT_EQ(remove_stale_temps(dir / "missing" / "r.png"), 0u);  // no directory: nothing to do
}

class TempCleanupOnSignal : public testing::TestWithParam<int> {};

// The registered file goes, an unregistered one stays, and the process dies of the signal.
TEST_P(TempCleanupOnSignal, RemovesRegisteredFilesAndDiesOfTheSignal) {
  const ScratchDir dir;
  const int sig = GetParam();
  const int status = in_child([&] {
    install_temp_cleanup_handlers();
    TempRegistration kept(dir / "kept");
    write_text(dir / "kept", "released before the signal");
    kept.release();
    TempRegistration temp(dir / "temp");
    write_text(dir / "temp", "partial");
    raise(sig);
    return 0;  // not reached: the default action ends the process
  });
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
  EXPECT_EQ(dir.names(), std::set<std::string>{"kept"});
}

INSTANTIATE_TEST_SUITE_P(Signals, TempCleanupOnSignal, testing::Values(SIGINT, SIGTERM, SIGHUP));

TEST(TempFiles, ASignalDuringADeferralComesAfterIt) {
  const ScratchDir dir;
  const int status = in_child([&] {
    install_temp_cleanup_handlers();
    TempRegistration temp(dir / "temp");
    write_text(dir / "temp", "partial");
    {
      const SignalDeferral defer;
      raise(SIGTERM);
      write_text(dir / "finished", "the deferred section ran to its end");
    }
    write_text(dir / "after", "not reached");
    return 0;
  });
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_EQ(dir.names(), std::set<std::string>{"finished"});
}

// A signal the caller ignored (nohup, a background job's SIGINT) stays ignored.
TEST(TempFiles, ASignalIgnoredAtTheStartStaysIgnored) {
  const ScratchDir dir;
  const int status = in_child([&] {
    signal(SIGHUP, SIG_IGN);
    install_temp_cleanup_handlers();
    TempRegistration temp(dir / "temp");
    write_text(dir / "temp", "kept");
    raise(SIGHUP);
    return 7;
  });
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 7) << status;
  EXPECT_EQ(dir.names(), std::set<std::string>{"temp"});
}

TEST(TempFiles, TheTableIsFixedAndSaysSoWhenFull) {
  std::vector<std::unique_ptr<TempRegistration>> all;
  for (std::size_t i = 0; i < TempRegistration::kSlots; ++i)
    all.push_back(std::make_unique<TempRegistration>("/nonexistent/" + std::to_string(i)));
  EXPECT_THROW(TempRegistration("/nonexistent/one-too-many"), std::length_error);
  all.pop_back();
  EXPECT_NO_THROW(TempRegistration("/nonexistent/fits-again"));
  EXPECT_THROW(TempRegistration(std::string(TempRegistration::kMaxPath, 'x')), std::length_error);
}

}  // namespace
}  // namespace bvhlab
