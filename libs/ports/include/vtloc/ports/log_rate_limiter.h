#pragma once
// Token bucket for warning lines: a peer that sends garbage at a high rate must not flood the
// log. Up to `burst` lines pass at once, then `per_second` on average; lines refused are counted
// so the next line that passes can say how many were suppressed.
#include <chrono>
#include <cstdint>

namespace vtloc::ports {

class LogRateLimiter {
 public:
  using Clock = std::chrono::steady_clock;
  LogRateLimiter(double per_second, double burst);

  /// Whether a line may be written at `now` (counts it as suppressed otherwise).
  bool allow(Clock::time_point now);
  /// Lines suppressed since the last call; resets the count.
  std::uint64_t take_suppressed();

 private:
  double per_second_, burst_, tokens_;
  Clock::time_point last_{};
  bool started_ = false;
  std::uint64_t suppressed_ = 0;
};

}  // namespace vtloc::ports
