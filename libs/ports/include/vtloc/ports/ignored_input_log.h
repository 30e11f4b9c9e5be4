#pragma once
// The log of one input port's ignored (malformed or out-of-bounds) messages, for modules: every
// message is counted, at most one line per second reaches stderr ("<program>: <port>: message
// ignored: <reason>"), with how many were suppressed since the previous line.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include "vtloc/ports/log_rate_limiter.h"

namespace vtloc::ports {

class IgnoredInputLog {
 public:
  IgnoredInputLog(std::string program, std::string port)
      : prefix_(std::move(program) + ": " + std::move(port) + ": message ignored: ") {}
  void ignored(const std::string& reason);
  std::uint64_t total() const { return total_.load(); }

 private:
  std::string prefix_;
  std::mutex mutex_;
  LogRateLimiter limiter_{1.0, 1.0};
  std::atomic<std::uint64_t> total_{0};
};

}  // namespace vtloc::ports
