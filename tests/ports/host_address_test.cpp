// The address a port binds and registers: YARP_IP's prefix, the address that reaches the name
// server, loopback otherwise; and the address registered for YARP_IP=0.0.0.0.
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

const std::vector<NetworkInterface> kTwoNets{{"lo", "127.0.0.1", true, true},
                                             {"veth0", "10.23.0.2", true, false},
                                             {"veth0", "10.24.0.2", true, false}};

TEST(HostAddress, YarpIpIsAPrefixOfALocalAddress) {
  // As YARP's NameClient::registerName: the first address that starts with $YARP_IP.
  EXPECT_EQ(choose_bind_address("10.24", std::nullopt, kTwoNets), "10.24.0.2");
  EXPECT_EQ(choose_bind_address("10.2", std::nullopt, kTwoNets), "10.23.0.2");
  EXPECT_EQ(choose_bind_address("10.23.0.2", std::nullopt, kTwoNets), "10.23.0.2");
  // It overrides the address towards the name server.
  EXPECT_EQ(choose_bind_address("10.24.", std::string("10.23.0.2"), kTwoNets), "10.24.0.2");
  EXPECT_EQ(choose_bind_address("127", std::string("10.23.0.2"), kTwoNets), "127.0.0.1");
  EXPECT_EQ(choose_bind_address("localhost", std::nullopt, kTwoNets), "127.0.0.1");
  EXPECT_EQ(choose_bind_address("0.0.0.0", std::nullopt, kTwoNets), "0.0.0.0");
  // An address this machine does not have is refused, naming the ones it has.
  try {
    choose_bind_address("192.168.", std::nullopt, kTwoNets);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("YARP_IP=192.168."), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("10.24.0.2"), std::string::npos) << e.what();
  }
  EXPECT_EQ(address_with_prefix("10.25", kTwoNets), std::nullopt);
}

TEST(HostAddress, WithoutYarpIpTheAddressThatReachesTheNameServer) {
  // What yarpserver registers for a port that sends "..." as its host: where it came from.
  EXPECT_EQ(choose_bind_address("", std::string("10.23.0.2"), kTwoNets), "10.23.0.2");
  EXPECT_EQ(choose_bind_address("", std::string("127.0.0.1"), kTwoNets), "127.0.0.1");
  // No name server (unregistered ports): loopback only.
  EXPECT_EQ(choose_bind_address("", std::nullopt, kTwoNets), "127.0.0.1");
}

TEST(HostAddress, SourceAddressTowardsLoopbackIsLoopback) {
  EXPECT_EQ(source_address_towards("127.0.0.1", 10000), "127.0.0.1");
  EXPECT_EQ(source_address_towards("localhost", 10000), "127.0.0.1");
}

}  // namespace
}  // namespace vtloc::ports
