#include "vtloc/ports/ignored_input_log.h"

#include <cstdio>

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
  line.push_back('\n');
  std::fwrite(line.data(), 1, line.size(), stderr);  // one write per line: no interleaving
  std::fflush(stderr);
}

}  // namespace vtloc::ports
