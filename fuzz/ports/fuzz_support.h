#pragma once
// What the transport layer's fuzz targets share: decoder limits small enough for libFuzzer's
// memory budget, and a check that aborts (a finding) when an invariant fails.
#include <cstdlib>

#include "vtloc/ports/bottle.h"

namespace vtloc::ports::fuzz {

inline BottleLimits limits() {
  BottleLimits l;
  l.max_bytes = 1 << 20;
  l.max_items = 1 << 16;
  return l;
}

inline void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace vtloc::ports::fuzz
