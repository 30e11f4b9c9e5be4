#pragma once
// vtloc-run --server /NODE: yarprun's node server (libs/ports run_protocol.h has the protocol).
// The RPC port is /NODE itself, registered with the property `yarprun true`; the processes it
// starts inherit its stdout and stderr (yarprun sends them to /dev/null) and get SIGTERM when it
// ends (quit, exit, SIGINT, SIGTERM), then SIGKILL after `stop_grace` seconds.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "process_table.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/rf_module.h"
#include "vtloc/ports/rpc.h"

namespace vtloc::run_server {

const ports::LogComponent& run_log();

struct RunSettings {
  std::string server;  // the node's port name, required (--server /NODE)
  std::size_t max_processes = 64;
  double stop_grace = 5.0;  // s between SIGTERM and SIGKILL when the server ends
};
RunSettings read_settings(const ports::ResourceFinder& rf);

class RunServerModule : public ports::RFModule {
 public:
  RunServerModule();
  bool configure(ports::ResourceFinder& rf) override;
  double getPeriod() override { return 0.2; }
  bool updateModule() override;
  bool close() override;

 private:
  // One request: the first of yarprun's groups present decides.
  void answer(const ports::Bottle& request, ports::Bottle& reply);
  using Handler = std::function<void(const ports::Bottle& request, ports::Bottle& reply)>;
  void start(const ports::Bottle& request, ports::Bottle& reply);

  RunSettings settings_;
  std::unique_ptr<ProcessTable> table_;  // made in configure; the port is closed before it goes
  // yarprun's requests are groups, not command words: the first key present decides, in
  // yarprun's order.
  std::vector<std::pair<std::string, Handler>> handlers_;
  ports::RpcServer port_;
  std::atomic<bool> exit_requested_{false};  // (exit) received
  bool exit_seen_ = false;                   // by updateModule, which ends the loop next time
};

}  // namespace vtloc::run_server
