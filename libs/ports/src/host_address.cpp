#include "vtloc/ports/host_address.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>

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

}  // namespace vtloc::ports
