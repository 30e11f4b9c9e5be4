// The open-time environment of a port, as real YARP 3.12.3 applied it (`yarp read` under
// yarpserver, loopback, 2026-12-18):
//   YARP_PORT_PREFIX=/pre YARP_PORTNUMBER_r=10123 yarp read /r        -> /pre/r on 10123
//   YARP_PORT_PREFIX=/pre YARP_PORTNUMBER_pre_s=10124 yarp read /s    -> /pre/s, 10124 unused
//   YARP_RENAME_t=/tt YARP_PORTNUMBER_t=10125 YARP_PORTNUMBER_tt=10126 yarp read /t -> /tt on 10125
// i.e. Port::open looks YARP_PORTNUMBER<safe> and YARP_RENAME<safe> up under the requested
// name, before the prefix (vtloc looked the socket number up under the prefixed name).
#include <gtest/gtest.h>

#include <cstdlib>

#include "vtloc/ports/port.h"
#include "vtloc/ports/tcp_stream.h"

using namespace vtloc::ports;

namespace {

PortOptions local() {
  PortOptions o;
  o.register_name = false;
  return o;
}

int free_port() {
  TcpListener l("127.0.0.1", 0);
  return l.port();
}

class PortOpenEnv : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const char* k : {"YARP_PORT_PREFIX", "YARP_PORTNUMBER_r", "YARP_PORTNUMBER_pre_r",
                          "YARP_RENAME_t", "YARP_PORTNUMBER_t", "YARP_PORTNUMBER_tt"})
      ::unsetenv(k);
  }
};

}  // namespace

TEST_F(PortOpenEnv, PortNumberIsLookedUpUnderTheRequestedNameNotThePrefixedOne) {
  const int wanted = free_port();
  int other = free_port();
  while (other == wanted) other = free_port();
  ::setenv("YARP_PORT_PREFIX", "/pre", 1);
  ::setenv("YARP_PORTNUMBER_r", std::to_string(wanted).c_str(), 1);
  ::setenv("YARP_PORTNUMBER_pre_r", std::to_string(other).c_str(), 1);
  Port p;
  p.open("/r", local());
  EXPECT_EQ(p.core().name(), "/pre/r");
  EXPECT_EQ(p.core().contact().port, wanted);
}

TEST_F(PortOpenEnv, PortNumberIsLookedUpUnderTheNameBeforeRenaming) {
  const int wanted = free_port();
  int other = free_port();
  while (other == wanted) other = free_port();
  ::setenv("YARP_RENAME_t", "/tt", 1);
  ::setenv("YARP_PORTNUMBER_t", std::to_string(wanted).c_str(), 1);
  ::setenv("YARP_PORTNUMBER_tt", std::to_string(other).c_str(), 1);
  Port p;
  p.open("/t", local());
  EXPECT_EQ(p.core().name(), "/tt");
  EXPECT_EQ(p.core().contact().port, wanted);
}
