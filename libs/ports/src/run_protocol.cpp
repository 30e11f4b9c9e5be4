#include "vtloc/ports/run_protocol.h"

#include <stdexcept>

#include "vtloc/ports/rpc.h"

namespace vtloc::ports::run {

std::vector<std::string> split_command(std::string_view command) {
  std::vector<std::string> out;
  std::string current;
  bool quoted = false, any = false;
  for (const char c : command) {
    if (c == '"') {
      quoted = !quoted;  // a quote separates words, as the space it becomes in parseArguments
      if (any) out.push_back(std::move(current));
      current.clear();
      any = false;
    } else if (c == ' ' && !quoted) {
      if (any) out.push_back(std::move(current));
      current.clear();
      any = false;
    } else {
      current.push_back(c);
      any = true;
    }
  }
  if (any) out.push_back(std::move(current));
  return out;
}

std::vector<std::pair<std::string, std::string>> split_environment(std::string_view env) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t start = 0;
  while (start <= env.size()) {
    const std::size_t end = std::min(env.find(';', start), env.size());
    const std::string_view piece = env.substr(start, end - start);
    if (const std::size_t eq = piece.find('='); eq != std::string_view::npos && eq > 0)
      out.emplace_back(std::string(piece.substr(0, eq)), std::string(piece.substr(eq + 1)));
    start = end + 1;
  }
  return out;
}

std::string started_text(const std::string& server, const std::string& tag,
                         const std::string& command, long pid) {
  return "STARTED: server=" + server + " alias=" + tag + " cmd=" + command +
         " pid=" + std::to_string(pid) + "\n";
}

std::string aborted_text(const std::string& server, const std::string& tag,
                         const std::string& command, const std::string& why) {
  return "ABORTED: server=" + server + " alias=" + tag + " cmd=" + command + "\n" + why + "\n";
}

RunClient::RunClient(std::string node, std::chrono::milliseconds timeout)
    : node_(std::move(node)), timeout_(timeout) {
  if (node_.empty() || node_.front() != '/') node_.insert(node_.begin(), '/');  // as YarpBroker
}

Bottle RunClient::request(const Bottle& message) const {
  Bottle msg;
  Bottle& on = msg.addList();
  on.addString("on");
  on.addString(node_);
  for (std::size_t i = 0; i < message.size(); ++i) msg.add(message.get(i));
  RpcClient client;
  PortOptions opts;
  opts.register_name = false;  // reached by the server's contact; nothing to clean up
  opts.timeout = timeout_;
  opts.connect_timeout = timeout_;
  client.open("/vtloc-run-client", opts);
  std::string why;
  if (!client.connect(node_, &why))
    throw std::runtime_error("node " + node_ + " cannot be reached (is `vtloc-run --server " +
                             node_ + "` or `yarprun --server " + node_ + "` running?): " + why);
  Bottle reply;
  if (!client.write(msg, reply, &why))
    throw std::runtime_error("node " + node_ + " did not answer: " + why);
  return reply;
}

StartReply RunClient::start(const std::string& tag, const std::string& command,
                            const std::string& workdir, const std::string& environment) const {
  Bottle msg;
  const auto group = [&](const char* key, const std::string& value) {
    Bottle& g = msg.addList();
    g.addString(key);
    g.addString(value);
  };
  group("cmd", command);
  group("as", tag);
  if (!workdir.empty()) group("workdir", workdir);
  if (!environment.empty()) group("env", environment);
  const Bottle reply = request(msg);
  StartReply r;
  r.pid = reply.get(0).isInteger() ? static_cast<long>(reply.get(0).asInt64()) : -1;
  r.text = reply.get(1).asString();
  if (r.text.empty()) r.text = reply.toString();
  return r;
}

bool RunClient::sigterm(const std::string& tag) const {
  Bottle msg;
  Bottle& g = msg.addList();
  g.addString("sigterm");
  g.addString(tag);
  return request(msg).get(0).asString() == "sigterm OK";
}

bool RunClient::kill(const std::string& tag, int signum) const {
  Bottle msg;
  Bottle& g = msg.addList();
  g.addString("kill");
  g.addString(tag);
  g.addInt32(signum);
  return request(msg).get(0).asString() == "kill OK";
}

bool RunClient::is_running(const std::string& tag) const {
  Bottle msg;
  Bottle& g = msg.addList();
  g.addString("isrunning");
  g.addString(tag);
  return request(msg).get(0).asString() == "running";
}

}  // namespace vtloc::ports::run
