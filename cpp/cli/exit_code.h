#pragma once
// The exit statuses of bvhlab's programs, what each means (the one account every program's help
// prints), and the failures that end a run with one of them.

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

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

/* What the status tells the caller, as its line of help says it. */
constexpr std::string_view exit_code_meaning(ExitCode code) {
  switch (code) {
    case ExitCode::success:
      return "success";
    case ExitCode::internal:
      return "internal error: one nothing foresaw (a bug; the message names it)";
    case ExitCode::usage:
      return "usage: a bad option, value or combination of options (nothing was done)";
    case ExitCode::verification:
      return "verification failure: a result disagreed with its reference";
    case ExitCode::out_of_memory:
      return "out of memory: the run needs more memory than is available";
    case ExitCode::io:
      return "input/output failure: a file could not be written or read";
  }
  return "";
}

/* "Exit status:" and one line for each of `codes`, in the order given: a program lists those it
   can end with. */
inline std::string exit_codes_help(std::initializer_list<ExitCode> codes) {
  std::string out = "Exit status:\n";
  for (const ExitCode code : codes)
    (out += "  " + std::to_string(int(code)) + "  ") += std::string(exit_code_meaning(code)) + "\n";
  return out;
}

/* Every status, for a program that can end with any of them. */
inline const std::string kExitCodesHelp =
    exit_codes_help({ExitCode::success, ExitCode::internal, ExitCode::usage, ExitCode::verification,
                     ExitCode::out_of_memory, ExitCode::io});

}  // namespace bvhlab::cli
