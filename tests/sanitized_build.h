#pragma once
// Whether this test binary runs under ASan+UBSan (the asan preset), where every simulated cycle
// costs about ten times more. The few tests that play long matches play shorter ones there: that
// build checks memory and undefined behaviour on the same code paths, while the release run keeps
// the full length for the facts that need it. Keeps the CI's sanitizer pass inside its budget.

namespace scorpius::test {

#ifdef SCORPIUS_SANITIZED
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

// The game seconds a long-match test plays: `release` normally, `sanitized` under ASan+UBSan.
constexpr double matchSeconds(double release, double sanitized) {
  return kSanitizedBuild ? sanitized : release;
}

}  // namespace scorpius::test
