#include "vtloc/ports/rpc.h"

namespace vtloc::ports {

void RpcServer::setHandler(RpcHandler h) {
  if (!h) {
    port_.setReader(nullptr);
    return;
  }
  port_.setReader([h = std::move(h)](const Message& msg, Bottle* reply) {
    Bottle request;
    try {
      request = Bottle::fromBinary(msg.object, default_dialect());
    } catch (const std::exception& e) {
      log_warn("rpc request from " + msg.sender + " ignored: " + e.what());
      return;
    }
    Bottle out;
    h(request, out);
    if (reply) *reply = std::move(out);
  });
}

void RpcServer::open(const std::string& name, PortOptions opts) {
  opts.allow_outputs = false;
  port_.open(name, opts);
}

void RpcClient::open(const std::string& name, PortOptions opts) {
  opts.max_outputs = 1;
  port_.open(name, opts);
}

bool RpcClient::connect(const std::string& server, std::string* why) {
  server_ = server;
  server_contact_.reset();
  return port_.addOutput(server, std::nullopt, why);
}

bool RpcClient::connect(const Contact& server, Carrier carrier, std::string* why) {
  server_contact_ = server;
  carrier_ = carrier;
  server_.clear();
  return port_.addOutput(server, carrier, why);
}

bool RpcClient::write(const Bottle& request, Bottle& reply, std::string* why) {
  if (port_.core().outputCount() == 0) {
    bool ok = false;
    if (server_contact_)
      ok = port_.addOutput(*server_contact_, carrier_, why);
    else if (!server_.empty())
      ok = port_.addOutput(server_, std::nullopt, why);
    if (!ok) {
      if (why && why->empty()) *why = "not connected";
      return false;
    }
  }
  return port_.write(request, reply, why);
}

}  // namespace vtloc::ports
