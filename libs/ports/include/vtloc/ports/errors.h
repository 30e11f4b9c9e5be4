#pragma once
// Exceptions of the port layer. Each message names what was being read and what was wrong.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace vtloc::ports {

// Malformed Bottle text or binary; `offset` is the byte position where the problem was found.
class ParseError : public std::runtime_error {
 public:
  ParseError(const std::string& what, std::size_t offset)
      : std::runtime_error(what + " (at byte " + std::to_string(offset) + ")"), offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

// A peer broke the wire protocol (bad magic, bad index, oversize message, ...).
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A socket operation did not complete within its timeout.
class TimeoutError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The connection was closed (EOF, reset, or closed locally).
class ConnectionClosed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vtloc::ports

// The port layer's one error style per kind of failure:
// - Exceptions for what the caller cannot sensibly go on from: malformed data (ParseError), a
//   peer breaking the protocol (ProtocolError), configuration (ConfigError, ini_error.h, also a
//   missing --from in ResourceFinder::configure), misuse (std::invalid_argument), failing to set
//   up a local resource (Port::open: bind, registration), and, inside the transport, socket
//   timeouts and closed connections (TimeoutError, ConnectionClosed).
// - bool + reason (`std::string* why`, AdminResult) for the calls YARP's API answers with a bool,
//   where a peer that is absent or gone is an expected outcome: connecting and asking a peer
//   (addOutput, RpcClient::connect/write, Port::write, connect_ports, disconnect_ports). They
//   never throw for an unreachable or vanished peer; the transport's exceptions stop there.
// - std::optional where "not there" is an answer (NameClient::query, connection_carrier).
