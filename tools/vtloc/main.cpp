// vtloc: a command-line companion like `yarp` (name, read, write, rpc, rpcserver, connect,
// disconnect, ping) that speaks YARP's protocol and finds the name server as YARP does.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "commands.h"
#include "vtloc/ports/dialect.h"

namespace {
const char* kHelp =
    "Usage: vtloc <command> [args] [options]\n"
    "  name query /port | name list | name register /port [carrier host port]\n"
    "  name unregister /port    talk to the name server ($YARP_CONFIG_HOME/yarp.conf)\n"
    "  name gc                  remove the registrations of ports that are gone\n"
    "  read /port [/src]        print each received Bottle as text, one per line\n"
    "  write /port [/dst ...]   send each line of standard input, parsed as a text Bottle\n"
    "  rpc /target              send each stdin line as a request, print each reply\n"
    "  rpcserver /port --echo   reply to every request with the request itself\n"
    "  connect A B [carrier]    connect output port A to input port B (tcp, fast_tcp, text,\n"
    "                           text_ack; default: B's registered carrier)\n"
    "  disconnect A B           remove the connection from A to B\n"
    "  ping /port               check that a port answers its admin protocol\n"
    "Options: --json (name, ping: JSON output), --envelope (read: print the envelope first),\n"
    "  --strict (read: no message dropped), --count N (read: exit after N messages),\n"
    "  --timeout S (rpc, ping), --dialect 3|4 (YARP wire dialect; default 3 or\n"
    "  $VTLOC_YARP_DIALECT), --help.\n"
    "Exit status: 0 on success, 1 on failure, 2 on bad usage.\n";
}  // namespace

namespace vtloc::tool {
void usage_error(const std::string& why) {
  std::fprintf(stderr, "vtloc: %s (see vtloc --help)\n", why.c_str());
  std::exit(2);
}
}  // namespace vtloc::tool

int main(int argc, char** argv) {
  using namespace vtloc::tool;
  if (argc < 2) usage_error("missing command");
  std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::fputs(kHelp, stdout);
    return 0;
  }
  Args a;
  for (int i = 2; i < argc; ++i) {
    std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(s + " needs a value");
      return argv[++i];
    };
    if (s == "--help" || s == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (s == "--json") {
      a.json = true;
    } else if (s == "--echo") {
      a.echo = true;
    } else if (s == "--envelope" || s == "envelope") {
      a.envelope = true;
    } else if (s == "--strict") {
      a.strict = true;
    } else if (s == "--count") {
      a.count = std::atol(value().c_str());
      if (a.count <= 0) usage_error("--count needs a positive number");
    } else if (s == "--timeout") {
      a.timeout = std::atof(value().c_str());
      if (a.timeout <= 0) usage_error("--timeout needs a positive number of seconds");
    } else if (s == "--dialect") {
      std::string d = value();
      if (d != "3" && d != "4") usage_error("--dialect must be 3 or 4");
      vtloc::ports::set_default_dialect(d == "4" ? vtloc::ports::Dialect::yarp4
                                                 : vtloc::ports::Dialect::yarp3);
    } else if (s.rfind("--", 0) == 0) {
      usage_error("unknown option '" + s + "'");
    } else {
      a.positional.push_back(s);
    }
  }
  static const std::map<std::string, int (*)(const Args&)> commands = {
      {"name", cmd_name},
      {"read", cmd_read},
      {"write", cmd_write},
      {"rpc", cmd_rpc},
      {"rpcserver", cmd_rpc_server},
      {"connect", cmd_connect},
      {"disconnect", cmd_disconnect},
      {"ping", cmd_ping}};
  auto it = commands.find(cmd);
  if (it == commands.end()) usage_error("unknown command '" + cmd + "'");
  block_stop_signals();
  try {
    return it->second(a);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtloc %s: %s\n", cmd.c_str(), e.what());
    return 1;
  }
}
