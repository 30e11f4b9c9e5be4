// LogComponent: the line format, the levels, and the rate limit on warnings only (expected
// stderr text written by hand).
#include <string>

#include "captured_stderr.h"
#include "vtloc/ports/log.h"

using vtloc::ports::LogComponent;
using vtloc::ports::LogLevel;
using vtloc::ports::LogRate;

TEST(LogComponent, PrefixesEveryLineWithItsName) {
  const LogComponent log("vtloc-test");
  EXPECT_EQ(captured_stderr([&] {
              log.info("ready");
              log.warn("odd input");
              log.debug("not shown at warn");
            }),
            "vtloc-test: ready\nvtloc-test: odd input\n");
}

TEST(LogComponent, LevelsQuietAndDebug) {
  LogComponent log("c");
  log.set_level(LogLevel::quiet);
  EXPECT_EQ(captured_stderr([&] {
              log.info("a");
              log.warn("b");
              log.debug("c");
            }),
            "");
  log.set_level(LogLevel::debug);
  EXPECT_EQ(captured_stderr([&] { log.debug("d"); }), "c: d\n");
}

TEST(LogComponent, RateLimitsWarningsButNotInfo) {
  // A burst of 2 within far less than a second (1 token per 1000 s): 2 of 5 warnings pass; the
  // info lines in between are never limited.
  const LogComponent log("p", LogRate{0.001, 2.0});
  const std::string text = captured_stderr([&] {
    for (char i = '0'; i < '5'; ++i) {  // not "w" + std::to_string(i): GCC 12 -Wrestrict
      log.warn(std::string{'w', i});
      log.info(std::string{'i', i});
    }
  });
  EXPECT_EQ(text, "p: w0\np: i0\np: w1\np: i1\np: i2\np: i3\np: i4\n");
}

TEST(LogComponent, PortLayerLevelIsSettable) {
  const LogLevel before = vtloc::ports::log_level();
  vtloc::ports::set_log_level(LogLevel::quiet);
  EXPECT_EQ(captured_stderr([] { vtloc::ports::log_warn("hidden"); }), "");
  vtloc::ports::set_log_level(LogLevel::warn);
  EXPECT_EQ(captured_stderr([] { vtloc::ports::log_warn("shown"); }), "vtloc-ports: shown\n");
  vtloc::ports::set_log_level(before);
}
