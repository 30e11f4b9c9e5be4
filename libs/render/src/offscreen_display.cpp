#include "vtloc/render/offscreen_display.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace vtloc::render {

OffscreenDisplay::OffscreenDisplay() {
  const char* display = std::getenv("DISPLAY");
  if (display && *display) {
    available_ = true;
    return;
  }
  // A parent that ignores SIGCHLD (yarpmanager's LocalBroker does, "avoiding zombie") hands
  // that on through exec: Xvfb's own children (xkbcomp) are then reaped by the kernel, its
  // wait fails with ECHILD, it cannot load its keymap and exits 1, and so would we. Reaping
  // is ours to do (the destructor waits for Xvfb), so the default comes back.
  struct sigaction chld {};
  if (sigaction(SIGCHLD, nullptr, &chld) == 0 && chld.sa_handler == SIG_IGN) {
    chld.sa_handler = SIG_DFL;
    sigaction(SIGCHLD, &chld, nullptr);
  }
  int fds[2];
  if (pipe(fds) != 0) {
    reason_ = std::string("pipe failed: ") + std::strerror(errno);
    return;
  }
  const std::string fd = std::to_string(fds[1]);  // before fork: the child only execs
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    reason_ = std::string("fork failed: ") + std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    return;
  }
  if (pid == 0) {
    close(fds[0]);
    // Its own process group: a signal sent to our group (Ctrl-C in a terminal, vtloc-manager
    // stopping a module) must not stop the X server under our window before we close it (Xlib
    // would exit the process on the broken connection). It still dies with us: SIGTERM when
    // the thread that forked (the constructor's) ends.
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);  // we already died before prctl
    // Quiet child: Xvfb writes the display number to fds[1] when it is ready.
    const int null = ::open("/dev/null", 0);
    if (null >= 0) {
      dup2(null, 1);
      dup2(null, 2);
    }
    execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-nolisten", "tcp", "-screen", "0",
           "1280x1024x24", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  pid_ = pid;
  std::string number;
  char c;
  while (read(fds[0], &c, 1) == 1 && c != '\n') number += c;
  close(fds[0]);
  if (number.empty()) {
    reason_ = "no DISPLAY and Xvfb could not be started (install the xvfb package)";
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
    return;
  }
  setenv("DISPLAY", (":" + number).c_str(), 1);
  available_ = true;
}

OffscreenDisplay::~OffscreenDisplay() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    unsetenv("DISPLAY");
  }
}

}  // namespace vtloc::render
