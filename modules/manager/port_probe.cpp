#include "port_probe.h"

#include <chrono>

#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/rpc.h"

namespace vtloc::manager {

bool is_loopback_host(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

bool port_alive(const ports::NameClient& names, const std::string& port, std::string* why) {
  std::optional<ports::Contact> c;
  try {
    c = names.query(port);
  } catch (const std::exception& e) {
    if (why) *why = std::string("name server: ") + e.what();
    return false;
  }
  if (!c || !c->valid()) {
    if (why) *why = port + " is not registered";
    return false;
  }
  if (!is_loopback_host(c->host)) {
    if (why) *why = port + " is registered on " + c->host + ": only local ports are contacted";
    return false;
  }
  try {
    ports::admin_request(*c, ports::Bottle::fromString("ver"), std::chrono::milliseconds(2000));
  } catch (const std::exception& e) {
    if (why) *why = port + " is registered but does not answer (" + e.what() + ")";
    return false;
  }
  return true;
}

bool port_answers(const ports::NameClient& names, const std::string& port,
                  const std::string& request, const std::string& reply, std::string* why) {
  if (!port_alive(names, port, why)) return false;
  try {
    ports::RpcClient client;
    ports::PortOptions o;
    o.register_name = false;  // an anonymous probe, nothing to clean up in the name server
    o.name_server = names.server();
    client.open("/vtloc-manager/probe", o);
    client.setTimeout(std::chrono::milliseconds(3000));
    const auto c = names.query(port);
    if (!c || !client.connect(*c, ports::Carrier::tcp, why)) return false;
    ports::Bottle answer;
    if (!client.write(ports::Bottle::fromString(request), answer, why)) return false;
    client.close();
    if (answer.toString() == reply || answer.get(0).asString() == reply) return true;
    if (why) *why = port + " answered '" + answer.toString() + "', expected '" + reply + "'";
  } catch (const std::exception& e) {
    if (why) *why = port + ": " + e.what();
  }
  return false;
}

}  // namespace vtloc::manager
