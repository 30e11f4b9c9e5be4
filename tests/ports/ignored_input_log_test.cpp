// IgnoredInputLog: every ignored message is counted, a burst yields one stderr line.
#include "vtloc/ports/ignored_input_log.h"

#include <string>

#include "captured_stderr.h"

TEST(IgnoredInputLog, CountsEveryMessageAndPrintsOneLinePerBurst) {
  const vtloc::ports::LogComponent prog("prog");
  vtloc::ports::IgnoredInputLog log(prog, "cloud:i");
  const std::string text = captured_stderr([&] {
    for (int i = 0; i < 100; ++i) log.ignored("bad " + std::to_string(i));
  });
  EXPECT_EQ(log.total(), 100u);
  // A burst well within one second: only the first line (the bucket holds one token).
  EXPECT_EQ(text, "prog: cloud:i: message ignored: bad 0\n");
}
