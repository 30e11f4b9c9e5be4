#include "vtloc/ports/log_rate_limiter.h"

#include <algorithm>
#include <stdexcept>

namespace vtloc::ports {

LogRateLimiter::LogRateLimiter(double per_second, double burst)
    : per_second_(per_second), burst_(burst), tokens_(burst) {
  if (!(per_second > 0.0) || !(burst >= 1.0))
    throw std::invalid_argument("log rate limiter: needs per_second > 0 and burst >= 1");
}

bool LogRateLimiter::allow(Clock::time_point now) {
  if (started_ && now > last_) {
    const double elapsed = std::chrono::duration<double>(now - last_).count();
    tokens_ = std::min(burst_, tokens_ + elapsed * per_second_);
  }
  if (!started_ || now > last_) last_ = now;
  started_ = true;
  if (tokens_ >= 1.0) {
    tokens_ -= 1.0;
    return true;
  }
  ++suppressed_;
  return false;
}

std::uint64_t LogRateLimiter::take_suppressed() {
  const std::uint64_t n = suppressed_;
  suppressed_ = 0;
  return n;
}

}  // namespace vtloc::ports
