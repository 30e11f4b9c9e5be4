// The warning rate limiter against a hand-computed token bucket on a fake clock.
#include "vtloc/ports/log_rate_limiter.h"

#include <gtest/gtest.h>

using vtloc::ports::LogRateLimiter;
using namespace std::chrono_literals;

TEST(LogRateLimiter, BurstThenSteadyRate) {
  LogRateLimiter limiter(16.0, 5.0);
  const auto t0 = LogRateLimiter::Clock::time_point{} + 100s;
  int passed = 0;
  for (int i = 0; i < 100; ++i) passed += limiter.allow(t0);
  EXPECT_EQ(passed, 5);  // the burst
  EXPECT_EQ(limiter.take_suppressed(), 95u);
  EXPECT_EQ(limiter.take_suppressed(), 0u);  // the count resets
  // 16 per second, tried every 1/64 s (exact in binary): every 4th try passes, 32 in 2 s.
  passed = 0;
  for (int k = 1; k <= 128; ++k)
    passed += limiter.allow(t0 + k * std::chrono::nanoseconds(15625000));
  EXPECT_EQ(passed, 32);
  EXPECT_EQ(limiter.take_suppressed(), 96u);
}

TEST(LogRateLimiter, RefillsUpToTheBurstOnly) {
  LogRateLimiter limiter(10.0, 3.0);
  const auto t0 = LogRateLimiter::Clock::time_point{} + 1s;
  EXPECT_TRUE(limiter.allow(t0));
  // An hour of silence refills to the burst (3), not to 36000.
  int passed = 0;
  for (int i = 0; i < 10; ++i) passed += limiter.allow(t0 + 1h);
  EXPECT_EQ(passed, 3);
}

TEST(LogRateLimiter, ClockGoingBackDoesNotRefill) {
  LogRateLimiter limiter(1.0, 1.0);
  const auto t0 = LogRateLimiter::Clock::time_point{} + 10s;
  EXPECT_TRUE(limiter.allow(t0));
  EXPECT_FALSE(limiter.allow(t0 - 5s));
  EXPECT_FALSE(limiter.allow(t0 + 500ms));
  EXPECT_TRUE(limiter.allow(t0 + 1s));
}

TEST(LogRateLimiter, RejectsBadParameters) {
  EXPECT_THROW(LogRateLimiter(0.0, 5.0), std::invalid_argument);
  EXPECT_THROW(LogRateLimiter(1.0, 0.5), std::invalid_argument);
}
