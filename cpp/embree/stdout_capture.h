#pragma once
// What a call writes to standard output, captured instead of printed: Embree writes its
// verbose statistics with std::cout and offers no other way to read them.

#include <functional>
#include <string>

namespace bvhlab::embree {

/* Runs fn() with file descriptor 1 redirected to a temporary file (not a pipe, which a long
   output would fill and block), flushing C and C++ streams on both sides, and returns what was
   written. Not for concurrent use with other writers to stdout. */
std::string capture_stdout(const std::function<void()>& fn);

}  // namespace bvhlab::embree
