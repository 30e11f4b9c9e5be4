#include "vtloc/ports/ignored_input_log.h"

namespace vtloc::ports {

void IgnoredInputLog::ignored(const std::string& reason) {
  ++total_;
  std::string line;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!limiter_.allow(LogRateLimiter::Clock::now())) return;
    line = prefix_ + reason;
    if (const std::uint64_t n = limiter_.take_suppressed(); n > 0)
      line += " (and " + std::to_string(n) + " more since the last report)";
  }
  log_.warn(line);
}

}  // namespace vtloc::ports
