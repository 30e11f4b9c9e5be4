// The address registered for a port bound to every interface (YARP_IP=0.0.0.0).
#include "vtloc/ports/host_address.h"

#include <gtest/gtest.h>

namespace vtloc::ports {
namespace {

TEST(HostAddress, EveryInterfaceRegistersAReachableOne) {
  const std::vector<NetworkInterface> lab{{"lo", "127.0.0.1", true, true},
                                          {"docker0", "172.17.0.1", false, false},
                                          {"eth0", "10.0.0.5", true, false},
                                          {"wlan0", "192.168.1.9", true, false}};
  // The first interface that is up and not loopback (docker0 is down).
  EXPECT_EQ(advertised_host("0.0.0.0", lab), "10.0.0.5");
  // Loopback only (a network namespace, a machine offline): 127.0.0.1.
  EXPECT_EQ(advertised_host("0.0.0.0", {{"lo", "127.0.0.1", true, true}}), "127.0.0.1");
  EXPECT_EQ(advertised_host("0.0.0.0", {}), "127.0.0.1");
  // A specific address is registered as it is.
  EXPECT_EQ(advertised_host("127.0.0.1", lab), "127.0.0.1");
  EXPECT_EQ(advertised_host("192.168.1.9", lab), "192.168.1.9");
}

}  // namespace
}  // namespace vtloc::ports
