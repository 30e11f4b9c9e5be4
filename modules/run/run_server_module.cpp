#include "run_server_module.h"

#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <sstream>
#include <thread>

#include "vtloc/ports/child_process.h"
#include "vtloc/ports/name_client.h"
#include "vtloc/ports/name_config.h"
#include "vtloc/ports/run_protocol.h"
#include "vtloc/ports/settings_reader.h"

namespace vtloc::run_server {

const ports::LogComponent& run_log() {
  static const ports::LogComponent log("vtloc-run", ports::LogRate{});
  return log;
}

RunSettings read_settings(const ports::ResourceFinder& rf) {
  rf.validateKeys({"server", "max_processes", "stop_grace"});
  const ports::SettingsReader top(rf);
  RunSettings s;
  s.server = rf.getString("server", "");
  if (s.server.empty()) top.fail("server", "is required: the node's port name (--server /NODE)");
  if (!ports::is_valid_port_name(s.server))
    top.fail("server", "\"" + s.server + "\" is not a port name (/NODE: starts with '/')");
  s.max_processes = static_cast<std::size_t>(top.integer("max_processes", 64, 1, 4096));
  s.stop_grace = top.in_range("stop_grace", s.stop_grace, 0.0, 600.0);
  return s;
}

RunServerModule::RunServerModule() {
  handlers_ = {
      {"which",
       [](const ports::Bottle& r, ports::Bottle& reply) {
         const std::string name = r.find("which").asString();
         const std::string path = name.empty() ? "" : ports::find_executable(name);
         reply.addString(path.empty() ? name : path);
       }},
      {"exit",
       [this](const ports::Bottle&, ports::Bottle& reply) {
         reply.addString("exit OK");
         exit_requested_ = true;  // the loop stops a cycle later, once the reply is out
       }},
      {"stdio",
       [this](const ports::Bottle& r, ports::Bottle& reply) {
         reply.addInt32(-1);
         reply.addString(ports::run::aborted_text(
             settings_.server, r.find("as").asString(), r.find("cmd").asString(),
             "stdio is not supported by vtloc-run (output goes to vtloc-run's own)"));
       }},
      {"cmd", [this](const ports::Bottle& r, ports::Bottle& reply) { start(r, reply); }},
      {"kill",
       [this](const ports::Bottle& r, ports::Bottle& reply) {
         const ports::Bottle g = r.findGroup("kill");
         const std::int64_t sig = g.get(2).isInteger() ? g.get(2).asInt64() : 0;
         const bool ok = sig >= 1 && sig <= SIGRTMAX &&
                         table_->signal(g.get(1).asString(), static_cast<int>(sig));
         reply.addString(ok ? "kill OK" : "kill FAILED");
       }},
      {"sigterm",
       [this](const ports::Bottle& r, ports::Bottle& reply) {
         reply.addString(table_->signal(r.find("sigterm").asString(), SIGTERM) ? "sigterm OK"
                                                                               : "sigterm FAILED");
       }},
      {"sigtermall",
       [this](const ports::Bottle&, ports::Bottle& reply) {
         table_->signal_all(SIGTERM);
         reply.addString("sigtermall OK");
       }},
      {"ps", [this](const ports::Bottle&, ports::Bottle& reply) { reply = table_->ps(); }},
      {"isrunning",
       [this](const ports::Bottle& r, ports::Bottle& reply) {
         reply.addString(table_->is_running(r.find("isrunning").asString()) ? "running"
                                                                            : "not running");
       }},
  };
}

void RunServerModule::start(const ports::Bottle& r, ports::Bottle& reply) {
  const ports::Value& cmd = r.find("cmd");
  const std::string command = cmd.isString() ? cmd.asString() : cmd.toString();
  const std::string tag = r.find("as").asString();
  StartResult s;
  if (tag.empty())
    s.why = "Can't execute command: no alias (as TAG)";
  else
    s = table_->start(tag, command, r.find("workdir").asString(), r.find("env").asString());
  if (s.pid > 0) {
    const std::string text = ports::run::started_text(settings_.server, tag, command, s.pid);
    run_log().info(text.substr(0, text.size() - 1));
    reply.addInt32(static_cast<std::int32_t>(s.pid));
    reply.addString(text);
    return;
  }
  const std::string text = ports::run::aborted_text(settings_.server, tag, command, s.why);
  run_log().warn("ABORTED alias=" + tag + " cmd=" + command + ": " + s.why);
  reply.addInt32(-1);
  reply.addString(text);
}

void RunServerModule::answer(const ports::Bottle& request, ports::Bottle& reply) {
  reply.clear();
  for (const auto& [key, handler] : handlers_) {
    if (request.check(key)) {
      handler(request, reply);
      return;
    }
  }
  std::string keys;
  for (const auto& h : handlers_) keys += (keys.empty() ? "" : ", ") + h.first;
  reply.addInt32(-1);
  reply.addString("unknown request " + request.toString().substr(0, 200) +
                  ": a yarprun request holds one of the groups (" + keys + ")");
}

bool RunServerModule::configure(ports::ResourceFinder& rf) {
  settings_ = read_settings(rf);
  table_ = std::make_unique<ProcessTable>(settings_.max_processes);
  setName(settings_.server);
  port_.setHandler(
      [this](const ports::Bottle& request, ports::Bottle& reply) { answer(request, reply); });
  ports::PortOptions opts;
  opts.max_message_bytes = 64 * 1024;  // a command line, not a payload
  port_.open(settings_.server, opts);
  // yarprun's registration: `yarp name runners` and yarpmanager find node servers by it.
  try {
    ports::NameClient().set_property(settings_.server, "yarprun", {"true"});
  } catch (const std::exception& e) {
    run_log().warn("could not set the yarprun property of " + settings_.server + ": " + e.what());
  }
  run_log().info("ready: node server " + settings_.server + " (at most " +
                 std::to_string(settings_.max_processes) + " processes)");
  return true;
}

bool RunServerModule::updateModule() {
  for (const std::string& line : table_->reap()) run_log().info(line);
  if (exit_seen_) {
    run_log().info("exit requested");
    return false;
  }
  exit_seen_ = exit_requested_.load();
  return true;
}

bool RunServerModule::close() {
  port_.close();
  if (!table_) return true;
  if (table_->running() > 0) {
    run_log().info("stopping " + std::to_string(table_->running()) + " processes (SIGTERM)");
    table_->signal_all(SIGTERM);
    const auto end =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(settings_.stop_grace);
    while (table_->running() > 0 && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (const std::string& line : table_->reap()) run_log().info(line);
  table_.reset();  // SIGKILL to what is left
  return true;
}

}  // namespace vtloc::run_server
