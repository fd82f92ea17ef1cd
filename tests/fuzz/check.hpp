// The fuzzers' assertion: a broken invariant aborts, which libFuzzer reports with the input that
// caused it; the line it names says which invariant (the harnesses assert many).
#pragma once

#include <cstdio>
#include <cstdlib>

namespace vservo::fuzz {

// The default arguments are evaluated at the caller (clang and gcc builtins): the caller's line.
inline void check(bool ok, const char* file = __builtin_FILE(), int line = __builtin_LINE()) {
  if (ok) return;
  std::fprintf(stderr, "fuzz: invariant broken at %s:%d\n", file, line);
  std::abort();
}

}  // namespace vservo::fuzz
