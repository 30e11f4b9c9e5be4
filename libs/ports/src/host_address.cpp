#include "vtloc/ports/host_address.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>

namespace vtloc::ports {

std::vector<NetworkInterface> local_interfaces() {
  std::vector<NetworkInterface> out;
  ifaddrs* all = nullptr;
  if (::getifaddrs(&all) != 0) return out;
  for (const ifaddrs* i = all; i; i = i->ifa_next) {
    if (!i->ifa_addr || i->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN] = {};
    const auto* in = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
    if (!::inet_ntop(AF_INET, &in->sin_addr, text, sizeof text)) continue;
    out.push_back({i->ifa_name ? i->ifa_name : "", text, (i->ifa_flags & IFF_UP) != 0,
                   (i->ifa_flags & IFF_LOOPBACK) != 0});
  }
  ::freeifaddrs(all);
  return out;
}

std::string advertised_host(const std::string& bound,
                            const std::vector<NetworkInterface>& interfaces) {
  if (bound != "0.0.0.0") return bound;
  for (const NetworkInterface& i : interfaces)
    if (i.up && !i.loopback && i.address.rfind("127.", 0) != 0) return i.address;
  return "127.0.0.1";
}

std::optional<std::string> address_with_prefix(const std::string& prefix,
                                               const std::vector<NetworkInterface>& interfaces) {
  for (const NetworkInterface& i : interfaces)
    if (i.address.rfind(prefix, 0) == 0) return i.address;
  return std::nullopt;
}

std::optional<std::string> source_address_towards(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 || !found)
    return std::nullopt;
  std::optional<std::string> out;
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in self{};
  socklen_t len = sizeof self;
  char text[INET_ADDRSTRLEN] = {};
  // connect() on a UDP socket only picks the route and the source address.
  if (fd >= 0 && ::connect(fd, found->ai_addr, found->ai_addrlen) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&self), &len) == 0 &&
      ::inet_ntop(AF_INET, &self.sin_addr, text, sizeof text))
    out = text;
  if (fd >= 0) ::close(fd);
  ::freeaddrinfo(found);
  return out;
}

std::string choose_bind_address(const std::string& yarp_ip,
                                const std::optional<std::string>& towards_name_server,
                                const std::vector<NetworkInterface>& interfaces) {
  if (yarp_ip == "0.0.0.0") return yarp_ip;
  if (yarp_ip == "localhost") return "127.0.0.1";
  if (!yarp_ip.empty()) {
    if (auto a = address_with_prefix(yarp_ip, interfaces)) return *a;
    std::string all;
    for (const NetworkInterface& i : interfaces) all += (all.empty() ? "" : ", ") + i.address;
    throw std::runtime_error("YARP_IP=" + yarp_ip +
                             " starts none of this machine's IPv4 addresses (" + all + ")");
  }
  return towards_name_server ? *towards_name_server : "127.0.0.1";
}

}  // namespace vtloc::ports
