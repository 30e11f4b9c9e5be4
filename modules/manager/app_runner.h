#pragma once
// Runs a loaded yarpmanager application as yarpmanager's `run` and `connect` do (yarp-protocol
// reference §7):
//   1. a module on node localhost (or 127.0.0.1) is started here, any other node names a node
//      server (/NODE: vtloc-run or YARP's yarprun), which must be registered before anything
//      starts and then starts, watches and stops the module over yarprun's protocol;
//   2. the application's external <dependencies> must exist;
//   3. for each module in order: wait for its <dependencies> ports (each with its timeout;
//      0 = no limit), start it (parameters, environment, YARP_PORT_PREFIX from <prefix>,
//      workdir), then wait 0.2 s plus its <ensure><wait when="start">;
//   4. make the <connection>s (with their protocol), retrying until both ends exist or the
//      connect timeout passes;
//   5. supervise until SIGINT/SIGTERM, --stop-after, or every module has ended; then stop the
//      modules in reverse order: SIGTERM, and SIGKILL after the grace period. Meanwhile, every
//      second, the connections are kept up: one that is missing (never made yet, e.g. a sensor
//      started later; cut by `disconnect`; lost with a module that died or restarted) is made
//      again as soon as both ends exist; and a module that ended is started again after 1 s
//      when its <ensure><restart> asks for it (at most `max` times).
// Progress goes to stderr, one line per event; report() is the final state as JSON.
#include <chrono>
#include <csignal>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "module_process.h"
#include "vtloc/ports/application.h"
#include "vtloc/ports/name_client.h"

namespace vtloc::manager {

struct RunOptions {
  bool run = false;
  bool connect = false;
  double stop_after = -1.0;       // s after the start; < 0: until a signal
  double grace = 10.0;            // s between SIGTERM and SIGKILL
  double connect_timeout = 20.0;  // s for all connections together
};

/// Logs "vtloc-manager: <message>" on stderr.
void note(const std::string& message);

class AppRunner {
 public:
  /// `stop` is set asynchronously (signal handler); every wait checks it.
  AppRunner(ports::Application app, RunOptions options, const volatile std::sig_atomic_t& stop);
  ~AppRunner();

  /// Checks that every module can be launched here (node, executable, parameters); throws
  /// std::runtime_error naming the module and the problem.
  void check() const;
  /// Every node server the modules name is registered (before anything starts).
  void check_nodes() const;
  /// The whole run; returns the exit status (0: every module started and ended cleanly).
  int execute();
  nlohmann::json report() const;

 private:
  struct ModuleState {
    const ports::AppModule* spec = nullptr;
    std::unique_ptr<ModuleProcess> process;
    std::string state = "pending";  // pending, waiting, running, exited, stopped, killed, failed
    std::string detail;
    int restarts = 0;
    std::chrono::steady_clock::time_point restart_at{};  // state "restarting"
  };
  struct ConnectionState {
    const ports::AppConnection* spec = nullptr;
    bool connected = false;
    bool rejected = false;  // cannot be made here (protocol)
    std::string detail;
    // The destination's address when the connection was made: a restarted destination has a
    // new one, and the source's output to the old address is then a dead one.
    std::optional<ports::Contact> destination;
  };

  bool stop_requested() const { return stop_ != 0; }
  bool wait_for(const ports::AppPortDependency& dependency, const std::string& who);
  bool launch(ModuleState& m);
  void connect_all();
  /// One attempt at every connection not made yet; returns how many are still missing.
  std::size_t connect_pending(bool log_success);
  void supervise();
  /// Marks the connections that no longer exist as missing (then connect_pending remakes them).
  void check_connections();
  /// A running module that ended: restarting (per its policy) or ended for good.
  void module_ended(ModuleState& m);
  void stop_all();
  bool sleep_for(double seconds);  // false when interrupted by a stop request

  ports::Application app_;
  RunOptions options_;
  const volatile std::sig_atomic_t& stop_;
  ports::NameClient names_;
  std::vector<ModuleState> modules_;
  std::vector<ConnectionState> connections_;
  bool failed_ = false;
};

}  // namespace vtloc::manager
