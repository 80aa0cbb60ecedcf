#include "bvhlab/io/file_sink.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace bvhlab {

namespace {

bool g_stdout_closed = false;

}  // namespace

std::size_t FileSink::pwrite(const void* data, std::size_t n, uint64_t offset) {
  if (error_ != 0) return 0;
  const char* p = static_cast<const char*>(data);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::pwrite(fd_, p + done, n - done, off_t(offset + done));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      error_ = w < 0 ? errno : ENOSPC;  // a write of nothing: the disk took no more
      break;
    }
    done += std::size_t(w);
  }
  end_ = std::max(end_, offset + done);
  return done;
}

std::size_t FileSink::pread(void* data, std::size_t n, uint64_t offset) const {
  char* p = static_cast<char*>(data);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t r = ::pread(fd_, p + done, n - done, off_t(offset + done));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    done += std::size_t(r);
  }
  return done;
}

std::string write_fully(int fd, std::string_view text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) return std::strerror(errno);
    if (w == 0) return std::strerror(ENOSPC);
    done += std::size_t(w);
  }
  return {};
}

void reserve_standard_streams() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    if (fd == 1) g_stdout_closed = true;
    // The lowest free number, which is fd itself: the lower ones are open by now.
    const int got = open("/dev/null", O_RDWR);
    if (got >= 0 && got != fd) close(got);
  }
}

bool stdout_was_closed() {
  return g_stdout_closed;
}

std::string write_stdout(std::string_view text) {
  if (g_stdout_closed) return "stdout is closed";
  if (std::string error = write_fully(STDOUT_FILENO, text); !error.empty()) return error;
  struct stat st = {};
  if (fstat(STDOUT_FILENO, &st) == 0 && S_ISREG(st.st_mode) && fsync(STDOUT_FILENO) != 0 &&
      errno != EINVAL && errno != EROFS)
    return std::strerror(errno);
  return {};
}

}  // namespace bvhlab
