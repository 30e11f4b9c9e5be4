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
