#pragma once
// A started module, as vtloc-manager supervises it: a child of this process (node localhost),
// or a process a node server (vtloc-run or YARP's yarprun, <node>/NODE</node>) started, asked
// about over yarprun's protocol as yarpmanager's YarpBroker does.
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "vtloc/ports/child_process.h"
#include "vtloc/ports/run_protocol.h"

namespace vtloc::manager {

class ModuleProcess {
 public:
  virtual ~ModuleProcess() = default;
  virtual long pid() const = 0;
  /// The exit status once the process has ended (non-blocking).
  virtual std::optional<int> poll() = 0;
  virtual void signal(int sig) = 0;
  /// How it ended ("exit 0", "signal 9", "ended on /node1").
  virtual std::string describe() const = 0;
};

class LocalProcess : public ModuleProcess {
 public:
  explicit LocalProcess(const ports::LaunchSpec& spec) : child_(spec) {}
  long pid() const override { return child_.pid(); }
  std::optional<int> poll() override { return child_.poll(); }
  void signal(int sig) override { child_.signal(sig); }
  std::string describe() const override { return child_.describe(); }

 private:
  ports::ChildProcess child_;
};

/// Started by (cmd ...) (as TAG) on the node; throws std::runtime_error with the node's answer
/// when it does not start. yarprun reports no exit status: an ended process counts as exit 0.
/// A node that stops answering for 3 s counts as the process having ended (status 1).
class NodeProcess : public ModuleProcess {
 public:
  NodeProcess(const std::string& node, std::string tag, const std::string& command,
              const std::string& workdir, const std::string& environment);
  long pid() const override { return pid_; }
  std::optional<int> poll() override;
  void signal(int sig) override;
  std::string describe() const override { return ended_how_; }
  const std::string& tag() const { return tag_; }

 private:
  ports::run::RunClient client_;
  std::string tag_;
  long pid_ = -1;
  std::optional<int> status_;
  std::string ended_how_;
  std::chrono::steady_clock::time_point next_check_{};
  std::optional<std::chrono::steady_clock::time_point> unreachable_since_;
};

}  // namespace vtloc::manager
