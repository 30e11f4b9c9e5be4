#pragma once
// The address a port registers when it listens on every interface (YARP_IP=0.0.0.0, or
// vtloc-server --ip 0.0.0.0): one that other machines can reach, not 127.0.0.1.
#include <string>
#include <vector>

namespace vtloc::ports {

struct NetworkInterface {
  std::string name;     // "lo", "eth0"
  std::string address;  // IPv4, dotted
  bool up = false;
  bool loopback = false;
};

/// This machine's IPv4 interfaces (getifaddrs), in the system's order.
std::vector<NetworkInterface> local_interfaces();

/// The host to register for a listener bound to `bound`: `bound` itself unless it is 0.0.0.0;
/// then the first interface that is up and not loopback, or 127.0.0.1 when there is none.
std::string advertised_host(const std::string& bound,
                            const std::vector<NetworkInterface>& interfaces);

}  // namespace vtloc::ports
