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

int cmdName(const Args& a);
int cmdRead(const Args& a);
int cmdWrite(const Args& a);
int cmdRpc(const Args& a);
int cmdRpcServer(const Args& a);
int cmdConnect(const Args& a);
int cmdDisconnect(const Args& a);
int cmdPing(const Args& a);

// Blocks SIGINT/SIGTERM in every thread; waitForSignal() then returns when one arrives.
void blockStopSignals();
void waitForSignal();

[[noreturn]] void usageError(const std::string& why);

}  // namespace vtloc::tool
