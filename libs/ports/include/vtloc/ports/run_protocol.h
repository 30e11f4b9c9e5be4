#pragma once
// yarprun's protocol (yarp::run::Run, YARP 3.12.3). A node server is an RPC port /NODE,
// registered with the property `yarprun true` (so `yarp name runners` lists it), that answers
// Bottles of groups, the first group present deciding:
//   (cmd "PROGRAM ARGS") (as TAG) [(workdir DIR)] [(env "K=V;K2=V2")]
//       -> PID "STARTED: server=/NODE alias=TAG cmd=PROGRAM ARGS pid=PID\n"
//          or -1 "ABORTED: server=/NODE alias=TAG cmd=PROGRAM ARGS\n<why>\n"
//   (kill TAG SIGNUM) -> "kill OK" | "kill FAILED"
//   (sigterm TAG)     -> "sigterm OK" | "sigterm FAILED"
//   (sigtermall)      -> "sigtermall OK"
//   (ps)              -> one ((pid N) (tag T) (status running|zombie) (cmd C) (env E)) each
//   (isrunning TAG)   -> "running" | "not running"
//   (which FILE)      -> the path of FILE in $PATH, or FILE
//   (exit)            -> "exit OK", and the server ends
// Clients (yarp run --on /NODE ..., yarpmanager's YarpBroker) add (on /NODE); the server
// ignores it. The command text is split as Run's parseArguments does: at spaces, "..." keeps
// its spaces and the quotes themselves are dropped; there is no other quoting or expansion.
#include <chrono>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vtloc/ports/bottle.h"

namespace vtloc::ports::run {

std::vector<std::string> split_command(std::string_view command);
// "K=V;K2=V2" (Run splits at ';' and putenv's each piece); pieces without '=' are dropped.
std::vector<std::pair<std::string, std::string>> split_environment(std::string_view env);

std::string started_text(const std::string& server, const std::string& tag,
                         const std::string& command, long pid);
std::string aborted_text(const std::string& server, const std::string& tag,
                         const std::string& command, const std::string& why);

struct StartReply {
  long pid = -1;     // > 0 when started
  std::string text;  // the server's STARTED/ABORTED text
};

// A client of one node server, as yarpmanager's YarpBroker talks to it: each request is a
// fresh connection (the server is found through the name server). Throws std::runtime_error
// when the node cannot be reached or does not answer within the timeout.
class RunClient {
 public:
  explicit RunClient(std::string node,
                     std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  const std::string& node() const { return node_; }

  StartReply start(const std::string& tag, const std::string& command,
                   const std::string& workdir = "", const std::string& environment = "") const;
  bool sigterm(const std::string& tag) const;
  bool kill(const std::string& tag, int signum) const;
  bool is_running(const std::string& tag) const;
  Bottle request(const Bottle& message) const;  // one exchange, (on /NODE) added

 private:
  std::string node_;
  std::chrono::milliseconds timeout_;
};

}  // namespace vtloc::ports::run
