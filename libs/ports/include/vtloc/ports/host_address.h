#pragma once
// Which address a port binds and registers (PortOptions::bind_address left empty), as a YARP
// port ends up with it (NameClient::registerName, yarpserver's cmdRegister, TcpAcceptor):
//  1. $YARP_IP: a prefix of one of this machine's IPv4 addresses ("10.23" or "10.23.0.2"), the
//     first address that starts with it, as YARP's registerName picks it; "0.0.0.0" binds every
//     interface and registers a reachable one (advertised_host). Matching none is an error.
//  2. else, with a name server: the address this machine reaches the name server from (the
//     route's source address). A YARP port registers its host as "..." and yarpserver fills in
//     the address the request came from, then the port listens there; vtloc works it out before
//     binding, so the OS still picks the port number. A name server on loopback (vtloc-server's
//     default, yarp.conf "127.0.0.1 ...") gives 127.0.0.1; one at 10.23.0.1 gives the address of
//     the interface that reaches it, which the server's other clients can reach too.
//  3. else 127.0.0.1.
// vtloc-server binds only its --ip (default 127.0.0.1): nothing listens beyond loopback unless
// YARP_IP, --ip or a yarp.conf naming a non-loopback server asks for it.
#include <optional>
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

/// The first interface address that starts with `prefix` (YARP_IP's rule); nullopt if none.
std::optional<std::string> address_with_prefix(const std::string& prefix,
                                               const std::vector<NetworkInterface>& interfaces);

/// The local IPv4 address the kernel would send from to reach host:port (a connected UDP
/// socket's own address: nothing is sent). nullopt when the host does not resolve or no route
/// leads there.
std::optional<std::string> source_address_towards(const std::string& host, int port);

/// Rules 1-3 above: `yarp_ip` is $YARP_IP ("" when unset), `towards_name_server` the source
/// address towards the name server (nullopt without one). Throws std::runtime_error when
/// `yarp_ip` matches no interface.
std::string choose_bind_address(const std::string& yarp_ip,
                                const std::optional<std::string>& towards_name_server,
                                const std::vector<NetworkInterface>& interfaces);

}  // namespace vtloc::ports
