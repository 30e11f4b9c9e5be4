#pragma once
// One launched process (yarprun's job for vtloc-manager, and vtloc-experiment --through-modules):
// fork + exec in its own process group (so a terminal's Ctrl-C reaches only the launcher, which
// then sends exactly one SIGTERM), with extra environment variables and a working directory. An
// exec failure is reported back through a close-on-exec pipe. If the launcher dies without stopping
// it, the child gets SIGTERM (Linux parent-death signal).
#include <sys/types.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vtloc::ports {

struct LaunchSpec {
  std::string executable;  // resolved path (or a name with '/', resolved by exec after chdir)
  std::vector<std::string> args;                                 // argv[1..]
  std::vector<std::pair<std::string, std::string>> environment;  // added/overridden, in order
  std::string workdir;                                           // "" = the launcher's
  std::string output_file;  // "" = inherit; else stdout and stderr appended to this file
};

class ChildProcess {
 public:
  /// Starts the child; throws std::runtime_error with the reason (exec failure included).
  explicit ChildProcess(const LaunchSpec& spec);
  ~ChildProcess();  // SIGKILL if still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// Non-blocking: the exit status once the child has ended (128 + signal when killed).
  std::optional<int> poll();
  bool running() { return !poll().has_value(); }
  /// Sends `sig` to the child's process group.
  void signal(int sig);
  /// How the child ended, as text ("exit 0", "signal 9").
  std::string describe() const;

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  int raw_status_ = 0;
};

/// The path of `name`: as given when it contains '/', else the calling program's own directory
/// first, then $PATH. "" when not found (or not executable).
std::string find_executable(const std::string& name);

}  // namespace vtloc::ports
