#pragma once
// Client of YARP's name-server text protocol (§1.2): one TCP connection per command,
// "NAME_SERVER <command>" out, reply lines in until "*** end of message" or a "[" line.

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vtloc/ports/name_config.h"

namespace vtloc::ports {

// Where a port can be reached.
struct Contact {
  std::string name;
  std::string host;
  int port = 0;
  std::string carrier = "tcp";
  bool valid() const { return !host.empty() && port > 0; }
  // "registration name /foo ip 127.0.0.1 port 12345 type tcp"
  std::string registrationLine() const;
  // Parses a registration line by whitespace tokens (needs >= 9, as NameClient::extractAddress).
  static std::optional<Contact> fromRegistration(std::string_view line);
};

class NameClient {
 public:
  // Uses find_name_server() (config file) at each command.
  NameClient() = default;
  explicit NameClient(NameServerAddress server) : server_(std::move(server)) {}

  void setTimeout(std::chrono::milliseconds t) { timeout_ = t; }
  NameServerAddress server() const;

  // Sends one command ("query /x"); returns the reply lines without the terminator.
  // bottle_mode ends the line in "\r\n" (register, set) instead of "\n".
  std::vector<std::string> command(std::string_view line, bool bottle_mode = false) const;

  // nullopt for unknown names. The namespace name is answered from the config file.
  std::optional<Contact> query(std::string_view name) const;
  // Registers `c` (host/port given) or lets the server choose (empty host, port 0).
  Contact registerName(const Contact& c) const;
  void unregisterName(std::string_view name) const;
  // What a YARP port tells the server once it listens (Port::open): its properties (offers,
  // accepts, ips, process), then `announce`, which lets the server restore persistent
  // connections to it.
  void set_property(std::string_view name, std::string_view key,
                    const std::vector<std::string>& values) const;
  void announce(std::string_view name) const;
  // A persistent connection src -> dest (YARP's connect with style.persistent): the server
  // makes it now if both ends are up and again whenever both are announced.
  void subscribe(std::string_view src, std::string_view dest, std::string_view carrier = "") const;
  void unsubscribe(std::string_view src, std::string_view dest) const;
  std::vector<Contact> list() const;

 private:
  std::optional<NameServerAddress> server_;
  std::chrono::milliseconds timeout_{5000};
};

}  // namespace vtloc::ports
