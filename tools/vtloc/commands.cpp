#include "commands.h"

#include <pthread.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/name_client.h"
#include "vtloc/ports/port.h"
#include "vtloc/ports/rpc.h"

namespace vtloc::tool {
using namespace vtloc::ports;

namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

const std::string& arg(const Args& a, std::size_t i, const char* what) {
  if (i >= a.positional.size()) usage_error(std::string("missing ") + what);
  return a.positional[i];
}

void check_port_name(const std::string& n) {
  if (!is_valid_port_name(n)) usage_error("'" + n + "' is not a port name (like /foo)");
}

nlohmann::json to_json(const Contact& c) {
  return {{"name", c.name}, {"host", c.host}, {"port", c.port}, {"carrier", c.carrier}};
}

// Text of one received object: a Bottle prints as YARP prints it.
std::string describe(const Message& m) {
  try {
    return Bottle::fromBinary(m.object).toString();
  } catch (const ParseError&) {
    return "<" + std::to_string(m.object.size()) + " bytes, not a Bottle>";
  }
}

}  // namespace

void block_stop_signals() {
  sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

void wait_for_signal() {
  sigset_t set = stop_signals();
  int sig = 0;
  sigwait(&set, &sig);
}

int cmd_name(const Args& a) {
  const std::string& sub = arg(a, 0, "name subcommand (query, list, register, unregister, gc)");
  NameClient nc;
  if (sub == "gc") {
    // The server removes the registrations of ports that no longer accept connections.
    const std::size_t before = nc.list().size();
    nc.command("gc");
    const std::size_t after = nc.list().size();
    std::printf("removed %zu registration%s of ports that are gone\n",
                before - std::min(before, after), before - std::min(before, after) == 1 ? "" : "s");
    return 0;
  }
  if (sub == "list") {
    auto all = nc.list();
    if (a.json) {
      nlohmann::json j = nlohmann::json::array();
      for (auto& c : all) j.push_back(to_json(c));
      std::cout << j.dump() << std::endl;
    } else {
      for (auto& c : all) std::cout << c.registrationLine() << "\n";
    }
    return 0;
  }
  const std::string& name = arg(a, 1, "port name");
  if (sub == "query") {
    auto c = nc.query(name);
    if (!c) {
      std::fprintf(stderr, "vtloc name: %s is not registered\n", name.c_str());
      return 1;
    }
    if (a.json) {
      std::cout << to_json(*c).dump() << std::endl;
    } else {
      std::cout << c->registrationLine() << std::endl;
    }
    return 0;
  }
  if (sub == "register") {
    Contact c{name, "", 0, "tcp"};
    if (a.positional.size() >= 5) {
      c.carrier = a.positional[2];
      c.host = a.positional[3];
      c.port = std::atoi(a.positional[4].c_str());
    }
    Contact r = nc.registerName(c);
    std::cout << (a.json ? to_json(r).dump() : r.registrationLine()) << std::endl;
    return 0;
  }
  if (sub == "unregister") {
    nc.unregisterName(name);
    return 0;
  }
  usage_error("unknown name subcommand '" + sub + "'");
}

int cmd_read(const Args& a) {
  const std::string& name = arg(a, 0, "port name");
  check_port_name(name);
  std::mutex m;
  std::condition_variable cv;
  long received = 0;
  bool stop = false;
  Port port;
  port.setReader([&](const Message& msg, Bottle*) {
    std::string line = describe(msg);
    if (a.envelope && !msg.envelope.empty()) line = msg.envelope + " " + line;
    line.push_back('\n');
    std::fwrite(line.data(), 1, line.size(), stdout);
    std::fflush(stdout);
    std::lock_guard<std::mutex> lk(m);
    if (a.count > 0 && ++received >= a.count) {
      stop = true;
      cv.notify_all();
    }
  });
  port.open(name);
  if (a.positional.size() > 1) {
    AdminResult r = connect_ports(NameClient(), a.positional[1], port.name());
    if (!r.ok) throw std::runtime_error(r.message);
  }
  std::thread sig([&] {
    wait_for_signal();
    std::lock_guard<std::mutex> lk(m);
    stop = true;
    cv.notify_all();
  });
  sig.detach();
  std::unique_lock<std::mutex> lk(m);
  cv.wait(lk, [&] { return stop; });
  lk.unlock();
  port.close();
  return 0;
}

int cmd_write(const Args& a) {
  const std::string& name = arg(a, 0, "port name");
  check_port_name(name);
  Port port;
  port.open(name);
  for (std::size_t i = 1; i < a.positional.size(); ++i) {
    std::string why;
    if (!port.addOutput(a.positional[i], std::nullopt, &why))
      throw std::runtime_error("cannot connect to " + a.positional[i] + ": " + why);
  }
  std::thread sig([] {
    wait_for_signal();
    std::exit(0);  // like yarp write: an interrupted writer just stops
  });
  sig.detach();
  std::string line;
  while (std::getline(std::cin, line)) {
    try {
      port.write(Bottle::fromString(line));
    } catch (const ParseError& e) {
      std::fprintf(stderr, "vtloc write: line ignored: %s\n", e.what());
    }
  }
  port.close();
  return 0;
}

int cmd_rpc(const Args& a) {
  const std::string& target = arg(a, 0, "target port");
  check_port_name(target);
  RpcClient client;
  PortOptions o;
  o.register_name = false;  // like yarp rpc's anonymous port
  client.open("/vtloc/rpc/" + std::to_string(::getpid()), o);
  if (a.timeout > 0)
    client.setTimeout(std::chrono::milliseconds(static_cast<long>(a.timeout * 1000)));
  std::string why;
  if (!client.connect(target, &why))
    throw std::runtime_error("cannot connect to " + target + ": " + why);
  std::string line;
  int status = 0;
  while (std::getline(std::cin, line)) {
    Bottle req;
    try {
      req = Bottle::fromString(line);
    } catch (const ParseError& e) {
      std::fprintf(stderr, "vtloc rpc: line ignored: %s\n", e.what());
      continue;
    }
    Bottle reply;
    if (!client.write(req, reply, &why)) {
      std::fprintf(stderr, "vtloc rpc: no reply from %s: %s\n", target.c_str(), why.c_str());
      status = 1;
      continue;
    }
    std::cout << reply.toString() << std::endl;
  }
  client.close();
  return status;
}

int cmd_rpc_server(const Args& a) {
  const std::string& name = arg(a, 0, "port name");
  check_port_name(name);
  if (!a.echo) usage_error("rpcserver needs --echo (the only behaviour it has)");
  RpcServer server;
  server.setHandler([](const Bottle& req, Bottle& reply) { reply = req; });
  server.open(name);
  wait_for_signal();
  server.close();
  return 0;
}

int cmd_connect(const Args& a) {
  const std::string& src = arg(a, 0, "source port");
  const std::string& dst = arg(a, 1, "destination port");
  std::string carrier = a.positional.size() > 2 ? a.positional[2] : "";
  if (!carrier.empty() && !carrier_from_name(carrier))
    usage_error("unknown carrier '" + carrier + "' (tcp, fast_tcp, text, text_ack)");
  AdminResult r = connect_ports(NameClient(), src, dst, carrier);
  std::fprintf(r.ok ? stdout : stderr, "%s\n", r.message.c_str());
  return r.ok ? 0 : 1;
}

int cmd_disconnect(const Args& a) {
  const std::string& src = arg(a, 0, "source port");
  const std::string& dst = arg(a, 1, "destination port");
  AdminResult r = disconnect_ports(NameClient(), src, dst);
  std::fprintf(r.ok ? stdout : stderr, "%s\n",
               r.ok ? r.message.c_str() : "Failure: no such connection");
  return r.ok ? 0 : 1;
}

int cmd_ping(const Args& a) {
  const std::string& name = arg(a, 0, "port name");
  NameClient nc;
  auto c = nc.query(name);
  if (!c) {
    std::fprintf(stderr, "vtloc ping: %s is not registered\n", name.c_str());
    return 1;
  }
  auto timeout =
      std::chrono::milliseconds(a.timeout > 0 ? static_cast<long>(a.timeout * 1000) : 5000);
  auto t0 = std::chrono::steady_clock::now();
  Bottle ver = admin_request(*c, Bottle::fromString("[ver]"), timeout);
  double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  bool ok = ver.get(0).asString() == "ver";
  if (a.json) {
    std::cout << nlohmann::json{{"port", to_json(*c)},
                                {"ok", ok},
                                {"reply", ver.toString()},
                                {"ms", ms}}
                     .dump()
              << std::endl;
  } else {
    std::printf("%s at %s:%d answers %s (%.3f ms)\n", name.c_str(), c->host.c_str(), c->port,
                ver.toString().c_str(), ms);
  }
  return ok ? 0 : 1;
}

}  // namespace vtloc::tool
