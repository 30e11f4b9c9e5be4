#pragma once
// A display for off-screen rendering. Debian's VTK 9.1 renders only through X, so without a
// DISPLAY a private Xvfb (no TCP, started with -displayfd) runs for the object's lifetime and
// DISPLAY points at it; the destructor stops it and unsets DISPLAY again. The Xvfb runs in its
// own process group (signals to ours do not reach it, so it outlives our window until we close
// it) and gets SIGTERM if we die first (PR_SET_PDEATHSIG: construct it in a thread that lives
// at least as long as the object, e.g. main()). An inherited SIG_IGN for SIGCHLD (a process
// started by yarpmanager) is set back to the default first: Xvfb cannot start under it.
#include <string>

namespace vtloc::render {

/// The current DISPLAY, or a private Xvfb for its lifetime.
class OffscreenDisplay {
 public:
  OffscreenDisplay();
  ~OffscreenDisplay();
  OffscreenDisplay(const OffscreenDisplay&) = delete;
  OffscreenDisplay& operator=(const OffscreenDisplay&) = delete;
  /// False (with a reason) when there is no display and Xvfb could not be started.
  bool available() const { return available_; }
  const std::string& reason() const { return reason_; }
  /// Whether a private Xvfb was started (false when DISPLAY was already set).
  bool started_xvfb() const { return pid_ > 0; }

 private:
  int pid_ = -1;
  bool available_ = false;
  std::string reason_;
};

}  // namespace vtloc::render
