// OffscreenDisplay as yarpmanager starts a module: yarpmanager-console's LocalBroker sets
// SIGCHLD to SIG_IGN ("avoiding zombie") before it forks and execs, and the module inherits
// that. Real yarpmanager 3.12.3 then reported "Failed to run vtloc-viewer on localhost": the
// private Xvfb's wait for xkbcomp failed with ECHILD and Xvfb exited 1.
#include "vtloc/render/offscreen_display.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

namespace {

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((std::filesystem::path(dir) / program).c_str(), X_OK) == 0)
      return true;
  return false;
}

void (*sigchld_handler())(int) {
  struct sigaction now {};
  sigaction(SIGCHLD, nullptr, &now);
  return now.sa_handler;
}

TEST(OffscreenDisplay, StartsXvfbWhenSigchldIsIgnoredAsUnderYarpmanager) {
  if (!on_path("Xvfb")) GTEST_SKIP() << "no Xvfb on PATH (package xvfb)";
  ::unsetenv("DISPLAY");
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ASSERT_EQ(sigaction(SIGCHLD, &ignore, nullptr), 0);
  {
    vtloc::render::OffscreenDisplay display;
    EXPECT_TRUE(display.available()) << display.reason();
    EXPECT_TRUE(display.started_xvfb());
    EXPECT_NE(std::getenv("DISPLAY"), nullptr);
    EXPECT_EQ(sigchld_handler(), SIG_DFL);  // our children are ours to reap again
  }
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
}

}  // namespace
