#pragma once
// One accepted connection of a port (YARP's PortCoreInputUnit).
#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "vtloc/ports/protocol.h"
#include "vtloc/ports/tcp_stream.h"

namespace vtloc::ports {

struct InputUnit {
  std::shared_ptr<TcpStream> stream;
  std::thread thread;
  std::string sender;  // set after the handshake
  Carrier carrier = Carrier::tcp;
  std::atomic<bool> ready{false};  // handshake done: listed as an input
  std::atomic<bool> done{false};
  std::atomic<bool> exited{false};  // its thread is returning: others may join it at once
  // A whole message has been read and its reply/ack is not yet written: closing the port waits
  // (bounded) for this to clear so that e.g. the [bye] of an RPC quit reaches the client.
  std::atomic<bool> busy{false};
  std::thread::id thread_id;
  std::atomic<long> tid{-1};  // the serving thread's kernel id (gettid), for [prop] [get]  // of
                              // `thread`, so close() from a handler does not wait on itself
};

// Marks an InputUnit busy for the lifetime of the guard.
class BusyGuard {
 public:
  explicit BusyGuard(InputUnit& unit) : unit_(unit) { unit_.busy = true; }
  ~BusyGuard() { unit_.busy = false; }
  BusyGuard(const BusyGuard&) = delete;
  BusyGuard& operator=(const BusyGuard&) = delete;

 private:
  InputUnit& unit_;
};

}  // namespace vtloc::ports
