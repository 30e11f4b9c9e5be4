#pragma once
// Does a port exist? As `yarp exists` checks it: registered with the name server AND answering
// its admin protocol (a stale registration of a dead process does not count). Only ports on
// this machine are ever contacted.
#include <string>

#include "vtloc/ports/name_client.h"

namespace vtloc::manager {

/// True for 127.0.0.0/8, ::1 and "localhost".
bool is_loopback_host(const std::string& host);

/// True when `port` is registered on a loopback address and answers [ver]; otherwise false
/// with `why` saying what is missing.
bool port_alive(const ports::NameClient& names, const std::string& port, std::string* why);

/// For <port request="..." reply="...">: sends `request` (Bottle text) as an RPC and checks
/// that the reply's text form (or its first item's string) equals `reply`.
bool port_answers(const ports::NameClient& names, const std::string& port,
                  const std::string& request, const std::string& reply, std::string* why);

}  // namespace vtloc::manager
