#pragma once
// The insertion-sort breakpoint tuned for this machine by `make tune-cutoff`, which writes it to
// results/HOST/tuned.json; the tools take it as their default when it is there.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace bvhlab {

struct TunedCutoff {
  std::size_t cutoff;
  std::filesystem::path source;
};

/* A tuned file that is there but cannot be used: one line naming the file and what is wrong.
   `unreadable` when it could not be read at all, else its content is wrong. */
struct TunedFileError : std::runtime_error {
  TunedFileError(const std::string& message, bool cannot_read)
      : std::runtime_error(message), unreadable(cannot_read) {}
  bool unreadable;
};

/* $BVHLAB_TUNED if set, else results/<hostname>/tuned.json under the source tree. Only names
   the file: nothing is read. */
std::filesystem::path tuned_path();

/* The tuned file's "cutoff": nullopt when there is no such file (not tuned yet). A file that is
   there must be a JSON object whose "cutoff" is a whole number from 1 to `max_cutoff`, the range
   --cutoff takes; anything else throws TunedFileError. */
std::optional<TunedCutoff> tuned_cutoff(const std::filesystem::path& path, std::size_t max_cutoff);

/* The same for tuned_path() and kMaxCutoff. */
std::optional<TunedCutoff> tuned_cutoff();

}  // namespace bvhlab
