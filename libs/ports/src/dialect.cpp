#include "vtloc/ports/dialect.h"

#include <atomic>
#include <cstdlib>
#include <string_view>

namespace vtloc::ports {
namespace {

Dialect fromEnvironment() {
  const char* env = std::getenv("VTLOC_YARP_DIALECT");
  if (env != nullptr && std::string_view(env) == "4") return Dialect::yarp4;
  return Dialect::yarp3;
}

std::atomic<Dialect>& current() {
  static std::atomic<Dialect> d{fromEnvironment()};
  return d;
}

}  // namespace

Dialect defaultDialect() { return current().load(std::memory_order_relaxed); }
void setDefaultDialect(Dialect d) { current().store(d, std::memory_order_relaxed); }

}  // namespace vtloc::ports
