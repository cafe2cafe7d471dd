#pragma once
// What every fuzz target asserts besides "no crash, no sanitizer report": a property that must
// hold for any input. A broken property aborts with a one-line reason, which libFuzzer records
// as a crash together with the input that broke it.

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace scorpius::fuzz {

inline void check(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

// Errors of every reader are one line (the project's bad-input rule).
inline void checkOneLine(std::string_view message) {
  check(!message.empty(), "an error without a message");
  check(message.find('\n') == std::string_view::npos, "an error message spans several lines");
}

}  // namespace scorpius::fuzz
