#pragma once
// Test helper: options for a port that no name server knows (reached by its contact), with an
// optional read/write timeout.
#include <chrono>

#include "vtloc/ports/port_core.h"

namespace vtloc::ports::test {

inline PortOptions local_port_options(std::chrono::milliseconds timeout = {}) {
  PortOptions o;
  o.register_name = false;
  o.timeout = timeout;
  return o;
}

}  // namespace vtloc::ports::test
