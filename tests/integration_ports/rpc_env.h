#pragma once
// YarpEnv plus what the module tests do over the network without knowing any module: RPC
// clients and calls, polling a status key, and connections made or awaited through the name
// server (geometry-free, so that tests of the port-only daemons need no more).
#include <memory>
#include <string>
#include <thread>

#include "fixture.h"
#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/rpc.h"

namespace vtloc::test {

/// Waits (bounded) until the name server lists the connection from -> to.
inline bool wait_connected(const ports::NameServerAddress& addr, const std::string& from,
                           const std::string& to) {
  for (int i = 0; i < test::scaled_attempts(600); ++i) {
    if (ports::connection_carrier(ports::NameClient(addr), from, to)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

class RpcEnv : public YarpEnv {
 protected:
  /// An RPC client connected to `server` (long reply timeout: localize takes seconds).
  std::unique_ptr<ports::RpcClient> rpc_client(const std::string& server) {
    auto c = std::make_unique<ports::RpcClient>();
    c->open("/test/rpc" + std::to_string(++clients_), port_options());
    c->setTimeout(std::chrono::seconds(120));
    std::string why;
    EXPECT_TRUE(c->connect(server, &why)) << why;
    return c;
  }

  ports::Bottle call(ports::RpcClient& c, const std::string& text) {
    ports::Bottle reply;
    std::string why;
    EXPECT_TRUE(c.write(ports::Bottle::fromString(text), reply, &why)) << text << ": " << why;
    return reply;
  }

  /// Polls `status` until `key` has at least `value` (bounded; a hang guard, not a timing test).
  bool wait_status(ports::RpcClient& c, const std::string& key, double value) {
    for (int i = 0; i < test::scaled_attempts(400); ++i) {
      const ports::Bottle s = call(c, "status");
      if (s.find(key).asFloat64(-1) >= value) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return false;
  }

  bool connect(const std::string& from, const std::string& to) {
    const ports::AdminResult r = ports::connect_ports(ports::NameClient(addr_), from, to, "tcp");
    EXPECT_TRUE(r.ok) << from << " -> " << to << ": " << r.message;
    return r.ok;
  }

  int clients_ = 0;
};

}  // namespace vtloc::test
