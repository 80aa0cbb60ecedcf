#pragma once
// The exit statuses of bvhlab's programs, and the failures that end a run with one of them.

#include <stdexcept>
#include <string>

namespace bvhlab::cli {

enum class ExitCode : int {
  success = 0,
  internal = 1,      /* an error nothing foresaw: a bug, the message names it */
  usage = 2,         /* a bad command line or bad input */
  verification = 3,  /* a result disagreed with its reference */
  out_of_memory = 4, /* the run would need, or needed, more memory than there is */
  io = 5,            /* a file could not be read or written */
};

/* A failure to report in one line and end the run with `code`. */
struct Failure : std::runtime_error {
  Failure(ExitCode failure_code, const std::string& message)
      : std::runtime_error(message), code(failure_code) {}
  ExitCode code;
};

struct UsageError : Failure {
  explicit UsageError(const std::string& message) : Failure(ExitCode::usage, message) {}
};

/* The exit statuses as help text, one line each. */
inline constexpr const char* kExitCodesHelp =
    "Exit status:\n"
    "  0  success\n"
    "  1  internal error: one nothing foresaw (a bug; the message names it)\n"
    "  2  usage: a bad option, value or combination of options (nothing was done)\n"
    "  3  verification failure: a result disagreed with its reference\n"
    "  4  out of memory: the run needs more memory than is available\n"
    "  5  input/output failure: a file could not be written or read\n";

}  // namespace bvhlab::cli
