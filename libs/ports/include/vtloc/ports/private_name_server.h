#pragma once
// A name server of one's own: vtloc-server started on a free loopback port with its client
// configuration in `config_home`, which this process (YARP_CONFIG_HOME) and the children it
// starts then use. For tools and benchmarks that run daemons without touching the user's YARP
// network (vtloc-experiment --through-modules, vtloc-latency-bench).
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "vtloc/ports/child_process.h"
#include "vtloc/ports/name_config.h"

namespace vtloc::ports {

class PrivateNameServer {
 public:
  /// Empties `config_home`, starts the server (its output in config_home/vtloc-server.log) and
  /// waits until it listens. Throws std::runtime_error with the reason.
  explicit PrivateNameServer(const std::filesystem::path& config_home);
  ~PrivateNameServer();  // SIGTERM, then SIGKILL after 5 s
  PrivateNameServer(const PrivateNameServer&) = delete;
  PrivateNameServer& operator=(const PrivateNameServer&) = delete;

  const NameServerAddress& address() const { return address_; }
  const std::filesystem::path& config_home() const { return home_; }
  /// The environment a child needs to find this server.
  std::vector<std::pair<std::string, std::string>> environment() const;

 private:
  std::filesystem::path home_;
  std::unique_ptr<ChildProcess> server_;
  NameServerAddress address_;
};

/// SIGTERM to `p`, then SIGKILL if it has not ended within `grace`; returns once it has ended.
void stop_child(ChildProcess& p, std::chrono::milliseconds grace);

}  // namespace vtloc::ports
