#pragma once
// The log of one input port's ignored (malformed or out-of-bounds) messages, for modules: every
// message is counted, at most one line per second (per port) reaches the module's log component
// ("<component>: <port>: message ignored: <reason>"), with how many were suppressed since the
// previous line.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include "vtloc/ports/log.h"
#include "vtloc/ports/log_rate_limiter.h"

namespace vtloc::ports {

class IgnoredInputLog {
 public:
  /// `log` must outlive this object.
  IgnoredInputLog(const LogComponent& log, std::string port)
      : log_(log), prefix_(std::move(port) + ": message ignored: ") {}
  void ignored(const std::string& reason);
  std::uint64_t total() const { return total_.load(); }

 private:
  const LogComponent& log_;
  std::string prefix_;
  std::mutex mutex_;
  LogRateLimiter limiter_{1.0, 1.0};
  std::atomic<std::uint64_t> total_{0};
};

}  // namespace vtloc::ports
