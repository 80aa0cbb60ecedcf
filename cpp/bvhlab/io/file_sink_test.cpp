#include "bvhlab/io/file_sink.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "bvhlab/testing/scratch_dir.h"

namespace bvhlab {
namespace {

using test::read_text;
using test::ScratchDir;

TEST(FileSink, WritesAtOffsetsAndKnowsItsEnd) {
  const ScratchDir dir;
  const int fd = open((dir / "f").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  FileSink sink(fd, dir / "f");
  EXPECT_EQ(sink.pwrite("hello world", 11, 0), 11u);
  EXPECT_EQ(sink.pwrite("W", 1, 6), 1u);  // back, as an encoder patches a header
  EXPECT_EQ(sink.end(), 11u);
  char back[5] = {};
  EXPECT_EQ(sink.pread(back, 5, 0), 5u);
  EXPECT_EQ(std::string(back, 5), "hello");
  EXPECT_EQ(sink.error(), 0);
  close(fd);
  EXPECT_EQ(read_text(dir / "f"), "hello World");
}

// A full disk: the write fails, the error is kept, and every later write fails too.
TEST(FileSink, KeepsTheFirstFailure) {
  const int fd = open("/dev/full", O_WRONLY);
  ASSERT_GE(fd, 0);
  FileSink sink(fd);
  EXPECT_LT(sink.pwrite("data", 4, 0), 4u);
  EXPECT_NE(sink.error(), 0);
  const int first = sink.error();
  EXPECT_EQ(sink.pwrite("more", 4, 4), 0u);
  EXPECT_EQ(sink.error(), first);
  close(fd);
}

TEST(WriteFully, ReportsAFullDeviceAndABrokenPipe) {
  const int full = open("/dev/full", O_WRONLY);
  ASSERT_GE(full, 0);
  EXPECT_EQ(write_fully(full, "report\n"), "No space left on device");
  close(full);
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  close(pipe_fds[0]);
  const auto old = signal(SIGPIPE, SIG_IGN);
  EXPECT_EQ(write_fully(pipe_fds[1], "report\n"), "Broken pipe");
  signal(SIGPIPE, old);
  close(pipe_fds[1]);
}

// More than a pipe holds at once: every partial write is continued.
TEST(WriteFully, WritesAllOfALargeTextThroughAPipe) {
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const std::string text(1 << 20, 'x');
  const pid_t reader = fork();
  if (reader == 0) {
    close(pipe_fds[1]);
    std::size_t total = 0;
    char buf[4096];
    for (ssize_t n; (n = read(pipe_fds[0], buf, sizeof buf)) > 0;) total += std::size_t(n);
    _exit(total == (1u << 20) ? 0 : 1);
  }
  close(pipe_fds[0]);
  EXPECT_EQ(write_fully(pipe_fds[1], text), "");
  close(pipe_fds[1]);
  int status = 0;
  waitpid(reader, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

// A closed stdout is taken by /dev/null, so that no file opened later gets descriptor 1, and
// the report is refused rather than lost there.
TEST(StandardStreams, AClosedStdoutIsReservedAndRefused) {
  const ScratchDir dir;
  const pid_t pid = fork();
  if (pid == 0) {
    close(STDOUT_FILENO);
    reserve_standard_streams();
    const int file = open((dir / "f").c_str(), O_WRONLY | O_CREAT, 0644);
    const bool ok = stdout_was_closed() && fcntl(STDOUT_FILENO, F_GETFD) != -1 && file != 1 &&
                    write_stdout("report\n") == "stdout is closed";
    _exit(ok ? 0 : 1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(read_text(dir / "f"), "");
}

}  // namespace
}  // namespace bvhlab
