#pragma once
// The client side of port admin (what `yarp connect`, `yarp disconnect`, `yarp exists` do):
// each request is a fresh text_ack connection named "admin" (protocol reference §3).

#include <chrono>
#include <optional>
#include <string>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/name_client.h"

namespace vtloc::ports {

// Sends one admin Bottle to the port at `c` and returns its reply; throws on I/O failure.
Bottle admin_request(const Contact& c, const Bottle& cmd,
                     std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));

struct AdminResult {
  bool ok = false;
  std::string message;  // the port's answer, or why it could not be asked
};

// yarp connect SRC DST [carrier]: [add] "<carrier>:/<dst>" to SRC; the carrier defaults to
// DST's registered type.
AdminResult connect_ports(const NameClient& nc, const std::string& src, const std::string& dst,
                          const std::string& carrier = "");
// yarp disconnect SRC DST: [del] "DST" to SRC.
AdminResult disconnect_ports(const NameClient& nc, const std::string& src, const std::string& dst);
// yarp wait / isConnected: the carrier of SRC's output to DST, if connected; nullopt also when
// the name server or SRC cannot be reached (never throws for them, as connect_ports).
std::optional<std::string> connection_carrier(const NameClient& nc, const std::string& src,
                                              const std::string& dst);

}  // namespace vtloc::ports
