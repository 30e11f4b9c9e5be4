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
};

}  // namespace vtloc::ports
