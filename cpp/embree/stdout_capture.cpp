#include "stdout_capture.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace bvhlab::embree {

namespace {

/* Restores fd 1 however fn() leaves, exceptions included. */
class Redirect {
 public:
  explicit Redirect(std::FILE* to) {
    std::cout.flush();
    std::fflush(stdout);
    saved_ = ::dup(1);
    if (saved_ < 0 || ::dup2(::fileno(to), 1) < 0)
      throw std::runtime_error("capture_stdout: cannot redirect standard output");
  }
  Redirect(const Redirect&) = delete;
  Redirect& operator=(const Redirect&) = delete;
  ~Redirect() {
    std::cout.flush();
    std::fflush(stdout);
    ::dup2(saved_, 1);
    ::close(saved_);
  }

 private:
  int saved_ = -1;
};

}  // namespace

std::string capture_stdout(const std::function<void()>& fn) {
  std::FILE* file = std::tmpfile();
  if (file == nullptr) throw std::runtime_error("capture_stdout: no temporary file");
  try {
    {
      Redirect redirect(file);
      fn();
    }
    std::string text;
    std::rewind(file);
    char buffer[4096];
    for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, file)) > 0;)
      text.append(buffer, got);
    std::fclose(file);
    return text;
  } catch (...) {
    std::fclose(file);
    throw;
  }
}

}  // namespace bvhlab::embree
