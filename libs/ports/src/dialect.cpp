#include "vtloc/ports/dialect.h"

#include <atomic>
#include <cstdlib>
#include <string_view>

namespace vtloc::ports {
namespace {

Dialect from_environment() {
  const char* env = std::getenv("VTLOC_YARP_DIALECT");
  if (env != nullptr && std::string_view(env) == "4") return Dialect::yarp4;
  return Dialect::yarp3;
}

std::atomic<Dialect>& current() {
  static std::atomic<Dialect> d{from_environment()};
  return d;
}

}  // namespace

Dialect default_dialect() { return current().load(std::memory_order_relaxed); }
void set_default_dialect(Dialect d) { current().store(d, std::memory_order_relaxed); }

}  // namespace vtloc::ports
