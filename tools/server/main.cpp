// vtloc-server: a YARP-compatible name server (yarpserver's options: --ip, --socket, --write).
#include <pthread.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "vtloc/ports/name_config.h"
#include "vtloc/ports/name_server.h"

namespace {

const char* kHelp =
    "Usage: vtloc-server [--ip ADDR] [--socket PORT] [--write] [--portdb FILE] [--json]\n"
    "                    [--dialect 3|4]\n"
    "A name server speaking YARP's protocol: stock YARP tools and vtloc ports register here.\n"
    "  --ip ADDR      address to listen on (default 127.0.0.1; 0.0.0.0 for every interface);\n"
    "                 a port whose yarp.conf names ADDR binds and registers the address that\n"
    "                 reaches it (its own YARP_IP, a prefix of a local address, overrides)\n"
    "  --socket PORT  TCP port (default 10000, or $YARP_PORT_RANGE; 0 lets the OS choose)\n"
    "  --write        write the client configuration file ($YARP_CONFIG_HOME/yarp.conf, or the\n"
    "                 namespace's file) so that clients find this server\n"
    "  --portdb FILE  keep the registrations in FILE, so that they survive a restart (written\n"
    "                 within 0.5 s of a change; on start, those of ports that are gone are\n"
    "                 dropped); default :memory:, as yarpserver's\n"
    "  --json         print {\"namespace\",\"host\",\"port\",\"config\"} on stdout once listening\n"
    "  --dialect 3|4  YARP wire dialect of Bottles (default 3, or $VTLOC_YARP_DIALECT)\n"
    "The namespace is $YARP_NAMESPACE or yarp_namespace.conf (default /root). Stops on "
    "SIGINT/SIGTERM.\n";

[[noreturn]] void fail(const std::string& why) {
  std::fprintf(stderr, "vtloc-server: %s (see --help)\n", why.c_str());
  std::exit(2);
}

int parse_port(const std::string& s) {
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < 0 || v > 65535) fail("bad port number '" + s + "'");
  return static_cast<int>(v);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vtloc::ports;
  NameServerOptions opts;
  opts.name_space = yarp_namespace();
  if (const char* range = std::getenv("YARP_PORT_RANGE")) opts.port = parse_port(range);
  bool write = false, json = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) fail(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--ip") {
      opts.ip = value();
    } else if (a == "--socket") {
      opts.port = parse_port(value());
    } else if (a == "--write") {
      write = true;
    } else if (a == "--portdb") {
      opts.port_db = value();
    } else if (a == "--json") {
      json = true;
    } else if (a == "--dialect") {
      std::string d = value();
      if (d != "3" && d != "4") fail("--dialect must be 3 or 4");
      set_default_dialect(d == "4" ? Dialect::yarp4 : Dialect::yarp3);
    } else {
      fail("unknown option '" + a + "'");
    }
  }
  // Signals are taken synchronously by sigwait below; every thread inherits the mask.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);

  NameServer server(opts);
  try {
    server.start();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtloc-server: %s\n", e.what());
    return 1;
  }
  NameServerAddress addr = server.address();
  std::string config = (yarp_config_home() / name_server_file_name(opts.name_space)).string();
  if (write) {
    try {
      write_name_server_file(config, addr);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vtloc-server: cannot write %s: %s\n", config.c_str(), e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "vtloc-server: %s listening on %s:%d%s\n", opts.name_space.c_str(),
               addr.host.c_str(), addr.port, write ? (" (wrote " + config + ")").c_str() : "");
  if (json) {
    nlohmann::json j{{"namespace", opts.name_space},
                     {"host", addr.host},
                     {"port", addr.port},
                     {"config", write ? config : std::string()}};
    std::cout << j.dump() << std::endl;
  }
  int sig = 0;
  sigwait(&set, &sig);
  std::fprintf(stderr, "vtloc-server: stopping (%s)\n", strsignal(sig));
  server.stop();
  return 0;
}
