#pragma once
// The files one run writes, committed together or not at all. Each is written beside its target
// under a temporary name (temp_files.h) and checked to the end: every write, its size, fsync and
// close. Only when all are written are they renamed over their targets, each rename undone if a
// later one fails; then their directories are synced. A failure, a destruction before commit()
// or a signal removes every temporary and leaves every target as it was, byte for byte.

#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bvhlab/io/file_sink.h"
#include "bvhlab/io/temp_files.h"

namespace bvhlab {

/* One file a run writes: what names it in messages (an option, "--out") and its path. */
struct OutputRequest {
  std::string label;
  std::filesystem::path path;
};

/* A message naming the output and its path in one line. `usage` for a request that can never
   work (two outputs naming one file); otherwise the file system refused. */
struct OutputError : std::runtime_error {
  OutputError(const std::string& message, bool bad_request)
      : std::runtime_error(message), usage(bad_request) {}
  bool usage;
};

/* Checks, before any work, that every output can be written: its directory exists and is
   writable, its target is not a directory nor anything but a regular file, its temporary's name
   fits, and no two outputs name one file (compared as weakly canonical paths, and by inode for
   files that exist). Throws OutputError naming the first problem. */
void check_outputs(const std::vector<OutputRequest>& outputs);

class OutputFiles {
 public:
  /* Checks the outputs (check_outputs), removes the temporaries that dead processes left of
     their targets, and installs the signal handlers that remove this run's. */
  explicit OutputFiles(std::vector<OutputRequest> outputs);
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  const std::vector<OutputRequest>& outputs() const { return outputs_; }

  /* Writes output i's temporary through `encode`, which writes into the sink and may throw a
     std::exception whose message says what failed. On any failure every temporary is removed
     and OutputError names the output. */
  void write(std::size_t i, const std::function<void(FileSink&)>& encode);

  /* Renames every output's temporary over its target (all must have been written) and syncs
     their directories. Throws OutputError naming the first that failed, after undoing the
     renames done before it where the file system can swap files (renameat2). */
  void commit();

 private:
  struct Pending {
    std::filesystem::path temp;
    std::unique_ptr<TempRegistration> registration;
    bool written = false;
  };
  [[noreturn]] void fail(std::size_t i, const std::string& what);
  void discard();

  std::vector<OutputRequest> outputs_;
  std::vector<Pending> pending_;
};

}  // namespace bvhlab
