#pragma once
// Subcommands of the `vtloc` tool (like `yarp`). Each returns the process exit code.
#include <string>
#include <vector>

namespace vtloc::tool {

struct Args {
  std::vector<std::string> positional;  // after the subcommand
  bool json = false;
  bool echo = false;
  bool envelope = false;
  bool strict = false;
  long count = -1;       // read: exit after this many messages
  double timeout = 0.0;  // rpc / ping: seconds (0: none / default)
};

int cmd_name(const Args& a);
int cmd_read(const Args& a);
int cmd_write(const Args& a);
int cmd_rpc(const Args& a);
int cmd_rpc_server(const Args& a);
int cmd_connect(const Args& a);
int cmd_disconnect(const Args& a);
int cmd_ping(const Args& a);

// Blocks SIGINT/SIGTERM in every thread; wait_for_signal() then returns when one arrives.
void block_stop_signals();
void wait_for_signal();

[[noreturn]] void usage_error(const std::string& why);

}  // namespace vtloc::tool
