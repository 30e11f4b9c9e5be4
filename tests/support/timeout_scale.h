#pragma once
// Bounded waits in the integration tests are stated for Release. Instrumented builds (ASan +
// UBSan) run the daemons several times slower (the localizer's grid takes ≈ 13 s to build instead
// of < 1 s): ctest passes VTLOC_TEST_TIMEOUT_SCALE, the same factor as the tests' time limits.
#include <cstdlib>

namespace vtloc::test {

inline int timeout_scale() {
  static const int scale = [] {
    const char* s = std::getenv("VTLOC_TEST_TIMEOUT_SCALE");
    const int v = s ? std::atoi(s) : 1;
    return v >= 1 ? v : 1;
  }();
  return scale;
}

/// `attempts` polls of a bounded wait, scaled for instrumented builds.
inline int scaled_attempts(int attempts) { return attempts * timeout_scale(); }

}  // namespace vtloc::test
