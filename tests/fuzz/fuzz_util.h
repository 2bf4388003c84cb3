#pragma once
// Shared by the libFuzzer targets (tests/fuzz/README.md): what counts as a finding. A target
// feeds its input to one reader; the reader may refuse it only with its documented error type.
// Anything else -- a crash, a sanitizer report, a leak, a hang, another exception -- aborts, so
// libFuzzer saves the input as crash-*.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace hmp::fuzz {

[[noreturn]] inline void Finding(const char* target, const std::string& what) {
  std::fprintf(stderr, "fuzz_%s: undocumented failure: %s\n", target, what.c_str());
  std::abort();
}

}  // namespace hmp::fuzz
