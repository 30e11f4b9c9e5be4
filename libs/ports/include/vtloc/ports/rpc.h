#pragma once
// RpcServer / RpcClient: request/reply over ports. A server accepts inputs only and always
// replies; a client has at most one output and waits for the reply (with a timeout).

#include <chrono>
#include <functional>
#include <string>

#include "vtloc/ports/port.h"

namespace vtloc::ports {

using RpcHandler = std::function<void(const Bottle& request, Bottle& reply)>;

class RpcServer {
 public:
  RpcServer() = default;
  // Handler runs in the connection's thread (one per client); set before open().
  void setHandler(RpcHandler h);
  // How replies go back over text carriers (port_core.h; set before open()).
  void setTextReplies(TextReplies style) { port_.setTextReplies(style); }
  void open(const std::string& name, PortOptions opts = {});
  void close() { port_.close(); }
  const std::string& name() const { return port_.name(); }
  // Without a handler: read a request, then reply() to it.
  bool read(Bottle& request) { return port_.read(request, true); }
  void reply(const Bottle& b) { port_.reply(b); }
  void interrupt() { port_.interrupt(); }
  Port& port() { return port_; }

 private:
  Port port_;
};

class RpcClient {
 public:
  RpcClient() = default;
  void open(const std::string& name, PortOptions opts = {});
  void close() { port_.close(); }
  // Connects to the server (by name, via the name server, or by contact).
  bool connect(const std::string& server, std::string* why = nullptr);
  bool connect(const Contact& server, Carrier carrier = Carrier::tcp, std::string* why = nullptr);
  // Reply timeout; an unanswered request fails and drops the connection (0 = wait forever).
  void setTimeout(std::chrono::milliseconds t) { port_.setTimeout(t); }
  // Sends `request` and waits for the reply. On a dropped connection, reconnects once to
  // the last server named in connect().
  bool write(const Bottle& request, Bottle& reply, std::string* why = nullptr);
  Port& port() { return port_; }

 private:
  Port port_;
  std::string server_;
  std::optional<Contact> server_contact_;
  Carrier carrier_ = Carrier::tcp;
};

}  // namespace vtloc::ports
