#pragma once
// The controller's side of the localizer's RPC (localize, tactile-on/off, get-estimate, status):
// one client, connected on first use and again after the localizer restarts, serialised so that
// the phase running and a status request never interleave their requests.
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "vtloc/geometry/pose.h"
#include "vtloc/ports/rpc.h"

namespace vtloc::controller {

/// A reply, or why there is none: the localizer unreachable (`reachable` false) or a [fail].
struct LocalizerReply {
  bool reachable = false;
  bool ok = false;
  std::string why;  // for !ok: the connection problem or the localizer's reason
  ports::Bottle reply;
};

struct LocalizerEstimate {
  geometry::Pose pose;
  std::int64_t steps = 0;
};

class LocalizerClient {
 public:
  LocalizerClient(std::string local_name, std::string server, ports::PortOptions options);
  ~LocalizerClient();

  /// Sends `request` and waits at most `timeout` for the reply.
  LocalizerReply call(const std::string& request, std::chrono::milliseconds timeout);
  /// get-estimate, decoded; nullopt with `why` set when there is none.
  std::optional<LocalizerEstimate> estimate(std::string& why, bool& reachable);
  const std::string& server() const { return server_; }

 private:
  std::string local_name_, server_;
  ports::PortOptions options_;
  std::mutex mutex_;
  ports::RpcClient client_;
  bool open_ = false, connected_ = false;
};

}  // namespace vtloc::controller
