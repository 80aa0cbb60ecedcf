#pragma once
// Writing to file descriptors with every call checked: a short write is continued, EINTR is
// retried, and the first failure is kept, so that a full disk or a closed pipe is an error and
// never a file or report silently cut short.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace bvhlab {

/* An open file written at explicit offsets (an image encoder may seek back to patch a header).
   Does not own the descriptor; `path` is the file's name, for messages and for encoders that
   want one. */
class FileSink {
 public:
  explicit FileSink(int fd, std::filesystem::path path = {}) : fd_(fd), path_(std::move(path)) {}

  /* Writes all `n` bytes at `offset`; returns how many were written, all of them unless it
     failed (then error() says why). After a failure every further write fails too. */
  std::size_t pwrite(const void* data, std::size_t n, uint64_t offset);
  /* Reads up to `n` bytes at `offset` (what was written before), for encoders that read back. */
  std::size_t pread(void* data, std::size_t n, uint64_t offset) const;

  /* One past the last byte written: the file's size once all went well. */
  uint64_t end() const { return end_; }
  /* The errno of the first failed write, 0 while none failed. */
  int error() const { return error_; }
  int fd() const { return fd_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  int fd_;
  std::filesystem::path path_;
  uint64_t end_ = 0;
  int error_ = 0;
};

/* Writes all of `text` to `fd`. Returns an error message (strerror), empty on success. */
std::string write_fully(int fd, std::string_view text);

/* Opens /dev/null on each of the descriptors 0, 1 and 2 that is closed, so that no file this
   process opens later takes the number of a standard stream (a report written to a closed
   stdout would otherwise land in whatever file got descriptor 1). Remembers which were closed;
   call once, first thing in main. */
void reserve_standard_streams();

/* Whether stdout was closed when reserve_standard_streams() ran. */
bool stdout_was_closed();

/* Writes `text` to stdout in full and, where stdout is a regular file, syncs it to the disk.
   Returns an error message, empty on success ("stdout is closed" where it was). */
std::string write_stdout(std::string_view text);

}  // namespace bvhlab
