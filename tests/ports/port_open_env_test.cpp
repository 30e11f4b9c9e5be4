// The open-time environment of a port, as real YARP 3.12.3 applied it (`yarp read` under
// yarpserver, loopback, 2026-12-18):
//   YARP_PORT_PREFIX=/pre YARP_PORTNUMBER_r=10123 yarp read /r        -> /pre/r on 10123
//   YARP_PORT_PREFIX=/pre YARP_PORTNUMBER_pre_s=10124 yarp read /s    -> /pre/s, 10124 unused
//   YARP_RENAME_t=/tt YARP_PORTNUMBER_t=10125 YARP_PORTNUMBER_tt=10126 yarp read /t -> /tt on 10125
// i.e. Port::open looks YARP_PORTNUMBER<safe> and YARP_RENAME<safe> up under the requested
// name, before the prefix (vtloc looked the socket number up under the prefixed name).
#include <gtest/gtest.h>

#include <cstdlib>

#include "local_port_options.h"
#include "vtloc/ports/port.h"
#include "vtloc/ports/tcp_stream.h"

using namespace vtloc::ports;

namespace {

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

// Opens `requested` with YARP_PORTNUMBER<safe> set to a free socket under `right` and to another
// one under `wrong`; the port must be named `expected` and listen on the first.
void expect_socket(const char* requested, const char* right, const char* wrong,
                   const std::string& expected) {
  const int wanted = free_port();
  int other = free_port();
  while (other == wanted) other = free_port();
  ::setenv(right, std::to_string(wanted).c_str(), 1);
  ::setenv(wrong, std::to_string(other).c_str(), 1);
  Port p;
  p.open(requested, vtloc::ports::test::local_port_options());
  EXPECT_EQ(p.core().name(), expected);
  EXPECT_EQ(p.core().contact().port, wanted);
}

}  // namespace

TEST_F(PortOpenEnv, PortNumberIsLookedUpUnderTheRequestedNameNotThePrefixedOne) {
  ::setenv("YARP_PORT_PREFIX", "/pre", 1);
  expect_socket("/r", "YARP_PORTNUMBER_r", "YARP_PORTNUMBER_pre_r", "/pre/r");
}

TEST_F(PortOpenEnv, PortNumberIsLookedUpUnderTheNameBeforeRenaming) {
  ::setenv("YARP_RENAME_t", "/tt", 1);
  expect_socket("/t", "YARP_PORTNUMBER_t", "YARP_PORTNUMBER_tt", "/tt");
}
