#pragma once
// The insertion-sort breakpoint tuned for this machine by `make tune-cutoff`, which writes it to
// results/HOST/tuned.json; the tools take it as their default when it is there.

#include <cstddef>
#include <filesystem>
#include <optional>

namespace bvhlab {

struct TunedCutoff {
  std::size_t cutoff;
  std::filesystem::path source;
};

/* $BVHLAB_TUNED if set, else results/<hostname>/tuned.json under the source tree. */
std::filesystem::path tuned_path();

/* The "cutoff" of the tuned file, if the file exists and holds one from 1 to kMaxCutoff. */
std::optional<TunedCutoff> tuned_cutoff();

}  // namespace bvhlab
