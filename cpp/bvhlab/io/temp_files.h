#pragma once
// The temporary files an output is written to before it is renamed over its target: one name
// pattern, ".<name>.bvhlab-tmp.<pid>" beside the target, so that one left by a killed process
// is recognisable; and a fixed table of them that a signal handler removes (SIGINT, SIGTERM,
// SIGHUP) before the process dies of the signal as it would have without the handler.

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string_view>

namespace bvhlab {

/* The temporary name for `target` of process `pid`: ".<name>.bvhlab-tmp.<pid>" beside it. */
std::filesystem::path temp_path_for(const std::filesystem::path& target, pid_t pid);

/* The pid in `file_name` if it is a temporary name of the file named `target_name`. */
std::optional<pid_t> temp_owner(std::string_view file_name, std::string_view target_name);

/* Removes the temporaries of `target` whose process no longer exists; those of live processes
   (this one included) stay. Returns how many were removed; errors are ignored (a temporary that
   cannot be removed costs only its space). */
std::size_t remove_stale_temps(const std::filesystem::path& target);

/* The handlers, installed once for SIGINT, SIGTERM and SIGHUP (a signal that was ignored when the
   process started stays ignored), unlink every registered path, then re-raise the signal with
   its default action. */
void install_temp_cleanup_handlers();

/* While one lives, the handlers note a signal instead of acting on it; when it ends, a noted
   signal is raised again. For a few system calls that must finish together, such as renaming
   several outputs into place: a signal then comes after them, not between two. */
class SignalDeferral {
 public:
  SignalDeferral();
  ~SignalDeferral();
  SignalDeferral(const SignalDeferral&) = delete;
  SignalDeferral& operator=(const SignalDeferral&) = delete;
};

/* A slot of the table, holding one path while the object lives; the path is removed by the
   handlers if a signal ends the process meanwhile. Throws std::length_error when all slots are
   taken or the path is too long for one. */
class TempRegistration {
 public:
  static constexpr std::size_t kSlots = 16;
  static constexpr std::size_t kMaxPath = 4096;

  explicit TempRegistration(const std::filesystem::path& path);
  ~TempRegistration();
  TempRegistration(const TempRegistration&) = delete;
  TempRegistration& operator=(const TempRegistration&) = delete;

  /* The handlers no longer remove the path (it was renamed, or removed already). */
  void release();

 private:
  int slot_ = -1;
};

}  // namespace bvhlab
