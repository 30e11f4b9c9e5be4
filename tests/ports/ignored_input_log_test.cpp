// IgnoredInputLog: every ignored message is counted, a burst yields one stderr line.
#include "vtloc/ports/ignored_input_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

TEST(IgnoredInputLog, CountsEveryMessageAndPrintsOneLinePerBurst) {
  char path[] = "/tmp/vtloc_ignored_log_XXXXXX";
  const int fd = ::mkstemp(path);
  ASSERT_GE(fd, 0);
  std::fflush(stderr);
  const int saved = ::dup(2);
  ::dup2(fd, 2);
  vtloc::ports::IgnoredInputLog log("prog", "cloud:i");
  for (int i = 0; i < 100; ++i) log.ignored("bad " + std::to_string(i));
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  ::close(fd);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  ::unlink(path);
  EXPECT_EQ(log.total(), 100u);
  // A burst well within one second: only the first line (the bucket holds one token).
  EXPECT_EQ(text.str(), "prog: cloud:i: message ignored: bad 0\n");
}
