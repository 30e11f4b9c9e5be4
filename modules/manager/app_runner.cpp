#include "app_runner.h"

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "argument_split.h"
#include "port_probe.h"
#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/protocol.h"

namespace vtloc::manager {

namespace {

using Clock = std::chrono::steady_clock;

bool same_address(const ports::Contact& a, const ports::Contact& b) {
  return a.host == b.host && a.port == b.port;
}

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

bool is_local_node(const std::string& node) {
  return node.empty() || node == "localhost" || node == "/localhost" || is_loopback_host(node);
}

std::string where(const ports::Application& app, int line) {
  return app.file + (line > 0 ? ":" + std::to_string(line) : "");
}

// A node server's port name, as YarpBroker makes it: "/" prefixed when missing.
std::string node_port(const std::string& node) {
  return !node.empty() && node.front() == '/' ? node : "/" + node;
}

// The yarprun alias of the index-th module: unique within the run, without spaces or '/'.
std::string node_tag(const ports::Application& app, std::size_t index, const std::string& name) {
  std::string tag = app.name + ":" + std::to_string(index) + ":" + name;
  for (char& c : tag)
    if (c == ' ' || c == '/' || c == '\t') c = ':';
  return tag;
}

}  // namespace

void note(const std::string& message) {
  std::fprintf(stderr, "vtloc-manager: %s\n", message.c_str());
  std::fflush(stderr);
}

AppRunner::AppRunner(ports::Application app, RunOptions options,
                     const volatile std::sig_atomic_t& stop)
    : app_(std::move(app)), options_(options), stop_(stop) {
  for (const auto& m : app_.modules) modules_.push_back(ModuleState{&m, nullptr, "pending", ""});
  for (const auto& c : app_.connections)
    connections_.push_back(ConnectionState{&c, false, false, "", std::nullopt});
}

AppRunner::~AppRunner() = default;

void AppRunner::check() const {
  for (const auto& m : app_.modules) {
    const std::string who = "module '" + m.name + "' (" + where(app_, m.line) + ")";
    const bool local = is_local_node(m.node);
    if (local && ports::find_executable(m.name).empty())
      throw std::runtime_error(who + ": executable not found next to vtloc-manager or in $PATH");
    try {
      split_arguments(m.parameters);
    } catch (const std::exception& e) {
      throw std::runtime_error(who + ": " + e.what());
    }
    if (!m.deployer.empty() || !m.display.empty() || !m.stdio.empty())
      note(who + ": <deployer>, <display> and <stdio> are ignored (output inherited" +
           (local ? std::string(")") : " by the node server)"));
    if (!m.prefix.empty() && m.prefix.front() != '/')
      throw std::runtime_error(who + ": prefix '" + m.prefix + "' must start with '/'");
  }
}

void AppRunner::check_nodes() const {
  for (const auto& m : app_.modules) {
    if (is_local_node(m.node)) continue;
    const std::string node = node_port(m.node);
    if (!names_.query(node))
      throw std::runtime_error("module '" + m.name + "' (" + where(app_, m.line) + ") runs on " +
                               node + ", which no node server serves: start `vtloc-run --server " +
                               node + "` (or yarprun --server " + node + ") on that machine");
  }
}

bool AppRunner::sleep_for(double seconds) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    if (stop_requested()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return !stop_requested();
}

bool AppRunner::wait_for(const ports::AppPortDependency& d, const std::string& who) {
  const auto t0 = Clock::now();
  note(who + ": waiting for " + d.port +
       (d.timeout > 0 ? " (timeout " + seconds_text(d.timeout) + ")" : " (no timeout)"));
  std::string why;
  for (;;) {
    const bool ok = d.request.empty() ? port_alive(names_, d.port, &why)
                                      : port_answers(names_, d.port, d.request, d.reply, &why);
    if (ok) {
      note(who + ": " + d.port + " is up after " + seconds_text(since(t0)));
      return true;
    }
    if (d.timeout > 0 && since(t0) >= d.timeout) {
      note(who + ": dependency " + d.port + " not met after " + seconds_text(d.timeout) + ": " +
           why);
      return false;
    }
    if (!sleep_for(0.1)) return false;
  }
}

bool AppRunner::launch(ModuleState& m) {
  const ports::AppModule& spec = *m.spec;
  std::vector<std::pair<std::string, std::string>> environment = spec.environment;
  if (!spec.prefix.empty()) environment.emplace_back("YARP_PORT_PREFIX", spec.prefix);
  std::string where_text;
  try {
    if (is_local_node(spec.node)) {
      ports::LaunchSpec launch;
      launch.executable = ports::find_executable(spec.name);
      launch.args = split_arguments(spec.parameters);
      launch.environment = environment;
      launch.workdir = spec.workdir;
      m.process = std::make_unique<LocalProcess>(launch);
      where_text = "pid " + std::to_string(m.process->pid());
    } else {
      // As YarpBroker::runProperty: the command line is the name and the parameters, the
      // environment "K=V;K2=V2".
      std::string env;
      for (const auto& [k, v] : environment) env += (env.empty() ? "" : ";") + k + "=" + v;
      const std::string command =
          spec.parameters.empty() ? spec.name : spec.name + " " + spec.parameters;
      const std::string tag =
          node_tag(app_, static_cast<std::size_t>(&m - modules_.data()), spec.name);
      m.process =
          std::make_unique<NodeProcess>(node_port(spec.node), tag, command, spec.workdir, env);
      where_text =
          "on " + node_port(spec.node) + " as " + tag + ", pid " + std::to_string(m.process->pid());
    }
  } catch (const std::exception& e) {
    m.state = "failed";
    m.detail = e.what();
    note("module " + spec.name + " failed to start: " + e.what());
    return false;
  }
  m.state = "running";
  std::string line = "started " + spec.name + " (" + where_text + ")";
  if (!spec.parameters.empty()) line += ": " + spec.parameters;
  if (!spec.prefix.empty()) line += " [prefix " + spec.prefix + "]";
  note(line);
  return true;
}

std::size_t AppRunner::connect_pending(bool log_success) {
  std::size_t missing = 0;
  for (auto& c : connections_) {
    if (c.connected || c.rejected) continue;
    const auto& s = *c.spec;
    std::string why;
    if (!port_alive(names_, s.from, &why) || !port_alive(names_, s.to, &why)) {
      c.detail = why;
      ++missing;
      continue;
    }
    try {
      const std::optional<ports::Contact> destination = names_.query(s.to);
      const bool same_destination =
          !c.destination || (destination && same_address(*destination, *c.destination));
      auto carrier = ports::connection_carrier(names_, s.from, s.to);
      if (carrier && same_destination) {
        c.connected = true;
        c.detail = "already connected (" + *carrier + ")";
      } else {
        // An output to the same name is replaced (after a restart of the destination it is
        // connected to the old, dead address).
        const ports::AdminResult r = ports::connect_ports(names_, s.from, s.to, s.protocol);
        c.connected = r.ok;
        c.detail = r.message;
      }
      if (c.connected) c.destination = destination;
    } catch (const std::exception& e) {
      c.detail = e.what();
    }
    if (!c.connected) {
      ++missing;
    } else if (log_success) {
      note("connected " + s.from + " -> " + s.to +
           (s.protocol.empty() ? "" : " (" + s.protocol + ")"));
    }
  }
  return missing;
}

void AppRunner::connect_all() {
  for (auto& c : connections_) {
    const std::string& protocol = c.spec->protocol;
    if (protocol == "mcast" || protocol == "udp") {
      c.detail = "protocol " + protocol + " is not supported (loopback tcp only, no multicast)";
    } else if (!protocol.empty() && !ports::carrier_from_name(protocol)) {
      c.detail = "unknown protocol '" + protocol + "' (tcp, fast_tcp, text, text_ack)";
    } else {
      continue;
    }
    c.rejected = true;
    note("not connecting " + c.spec->from + " -> " + c.spec->to + ": " + c.detail);
  }
  const auto t0 = Clock::now();
  while (connect_pending(true) > 0 && !stop_requested() && since(t0) < options_.connect_timeout)
    sleep_for(0.2);
  for (const auto& c : connections_) {
    if (!c.connected && !c.rejected) {
      note("not connected yet " + c.spec->from + " -> " + c.spec->to + ": " + c.detail +
           (options_.run ? " (retried while running)" : ""));
    }
  }
}

void AppRunner::supervise() {
  const auto t0 = Clock::now();
  auto last_retry = t0;
  if (options_.stop_after >= 0)
    note("running; stopping after " + seconds_text(options_.stop_after) +
         " (or on SIGINT/SIGTERM)");
  else
    note("running; SIGINT or SIGTERM stops the application");
  for (;;) {
    if (stop_requested()) {
      note("stop requested");
      return;
    }
    if (options_.stop_after >= 0 && since(t0) >= options_.stop_after) {
      note("--stop-after " + seconds_text(options_.stop_after) + " reached");
      return;
    }
    std::size_t alive = 0;
    for (auto& m : modules_) {
      if (m.state == "restarting" && Clock::now() >= m.restart_at && !launch(m)) failed_ = true;
      if (m.state == "running" && m.process && m.process->poll()) module_ended(m);
      if (m.state == "running" || m.state == "restarting") ++alive;
    }
    if (alive == 0) {
      note("no module is running any more");
      return;
    }
    if (options_.connect && since(last_retry) >= 1.0) {
      check_connections();
      connect_pending(true);
      last_retry = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

void AppRunner::module_ended(ModuleState& m) {
  const int status = *m.process->poll();
  m.detail = m.process->describe();
  const ports::AppModule& spec = *m.spec;
  const bool wanted = spec.restart == ports::AppModule::Restart::always ||
                      (spec.restart == ports::AppModule::Restart::on_failure && status != 0);
  if (wanted && m.restarts < spec.max_restarts) {
    ++m.restarts;
    m.state = "restarting";
    m.restart_at = Clock::now() + std::chrono::seconds(1);
    note("module " + spec.name + " ended (" + m.detail + "); restarting it in 1 s (restart " +
         std::to_string(m.restarts) + " of " + std::to_string(spec.max_restarts) + ")");
    return;
  }
  m.state = "exited";
  note("module " + spec.name + " ended on its own (" + m.detail + ")" +
       (wanted ? "; not restarted: " + std::to_string(spec.max_restarts) + " restarts used"
               : std::string()));
  if (status != 0) failed_ = true;
}

void AppRunner::check_connections() {
  for (auto& c : connections_) {
    if (!c.connected) continue;
    // Asked of the source port (nullopt when it is gone or no longer has the output) and of the
    // name server (a destination that restarted has a new address).
    const std::optional<ports::Contact> destination = names_.query(c.spec->to);
    const bool same_destination =
        destination && c.destination && same_address(*destination, *c.destination);
    if (same_destination && ports::connection_carrier(names_, c.spec->from, c.spec->to)) continue;
    c.connected = false;
    c.detail = "lost";
    note("connection " + c.spec->from + " -> " + c.spec->to + " lost; making it again when " +
         "both ends exist");
  }
}

void AppRunner::stop_all() {
  std::vector<ModuleState*> running;
  for (auto it = modules_.rbegin(); it != modules_.rend(); ++it) {
    if (it->process && it->state == "running" && !it->process->poll()) running.push_back(&*it);
  }
  const auto t0 = Clock::now();
  const int signals_before = stop_;
  for (ModuleState* m : running) {
    note("stopping " + m->spec->name + " (SIGTERM)");
    m->process->signal(SIGTERM);
  }
  for (;;) {
    bool any = false;
    const bool force = stop_ > signals_before && signals_before > 0;  // a second Ctrl-C
    for (ModuleState* m : running) {
      if (m->state != "running") continue;
      if (m->process->poll()) {
        m->state = "stopped";
        m->detail = m->process->describe();
        note("stopped " + m->spec->name + " (" + m->detail + ") after " + seconds_text(since(t0)));
        continue;
      }
      const double grace = std::max(options_.grace, m->spec->wait_stop);
      if (force || since(t0) >= grace) {
        note("killing " + m->spec->name + " (SIGKILL): " +
             (force ? std::string("second stop request")
                    : "still running " + seconds_text(grace) + " after SIGTERM"));
        m->process->signal(SIGKILL);
        while (!m->process->poll()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        m->state = "killed";
        m->detail = m->process->describe();
        failed_ = true;
        continue;
      }
      any = true;
    }
    if (!any) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int AppRunner::execute() {
  if (options_.run) check();  // --connect alone launches nothing: the modules are not checked
  if (options_.run || options_.connect) {
    const ports::NameServerAddress ns = names_.server();  // throws naming the missing file
    try {
      names_.list();
    } catch (const std::exception& e) {
      throw std::runtime_error("no name server answers at " + ns.host + ":" +
                               std::to_string(ns.port) +
                               " (start vtloc-server first): " + e.what());
    }
    note("application " + app_.name + " (" + app_.file + "), name server " + ns.host + ":" +
         std::to_string(ns.port));
  }
  if (options_.run) check_nodes();
  if (options_.run) {
    bool ok = true;
    for (const auto& d : app_.dependencies) ok = ok && wait_for(d, "application");
    for (auto& m : modules_) {
      if (!ok || stop_requested()) break;
      m.state = "waiting";
      for (const auto& d : m.spec->dependencies) {
        if (!(ok = wait_for(d, m.spec->name))) {
          m.state = "failed";
          m.detail = "dependency " + d.port + " not met";
          break;
        }
      }
      if (ok) ok = launch(m);
      if (ok) sleep_for(0.2 + m.spec->wait_start);
    }
    if (!ok) failed_ = true;
    if (!ok) note("start aborted: stopping what was started");
  }
  if (options_.connect && !failed_ && !stop_requested()) connect_all();
  if (options_.run) {
    if (!failed_) supervise();
    stop_all();
  } else if (options_.connect) {
    for (const auto& c : connections_)
      if (!c.connected) failed_ = true;
  }
  return failed_ ? 1 : 0;
}

nlohmann::json AppRunner::report() const {
  nlohmann::json j;
  j["application"] = app_.name;
  j["file"] = app_.file;
  j["ok"] = !failed_;
  j["modules"] = nlohmann::json::array();
  for (const auto& m : modules_) {
    nlohmann::json e;
    e["name"] = m.spec->name;
    e["node"] = m.spec->node;
    e["prefix"] = m.spec->prefix;
    e["parameters"] = m.spec->parameters;
    e["pid"] = m.process ? m.process->pid() : -1;
    e["state"] = m.state;
    e["detail"] = m.detail;
    e["restarts"] = m.restarts;
    j["modules"].push_back(e);
  }
  j["connections"] = nlohmann::json::array();
  for (const auto& c : connections_) {
    nlohmann::json e;
    e["from"] = c.spec->from;
    e["to"] = c.spec->to;
    e["protocol"] = c.spec->protocol;
    e["connected"] = c.connected;
    e["detail"] = c.detail;
    j["connections"].push_back(e);
  }
  return j;
}

}  // namespace vtloc::manager
