// yarpserver's command set (serversql NameServiceOnTriples, Subscriber): each command builds
// the reply Bottle yarpserver builds, and one renderer turns it into NAME_SER lines.
#include "vtloc/ports/name_server.h"

#include <algorithm>

#include "name_registry.h"
#include "port_database.h"
#include "subscriptions.h"
#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/tcp_stream.h"

namespace vtloc::ports {
namespace {

// yarpserver hands out sockets from its own port + 2 to + 9999 (NameServerContainer).
constexpr int kFirstSocketOffset = 2;
constexpr int kLastSocketOffset = 9999;
// The port database is written at most this often (a registration burst costs one write).
constexpr std::chrono::milliseconds kSavePeriod{500};
// A registered port that does not accept a connection within this is taken as gone (`gc`).
constexpr std::chrono::milliseconds kProbeTimeout{500};

// An argument as plain text (names, hosts and numbers alike); "" when absent.
std::string arg(const Bottle& b, std::size_t i) {
  if (i >= b.size()) return "";
  const Value& v = b.get(i);
  return v.isString() ? v.asString() : v.toString();
}

std::string without_quotes(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), '"'), s.end());
  return s;
}

// Whether a registered port still accepts a TCP connection (no handshake, no authentication).
bool accepts_connections(const Contact& c) {
  try {
    TcpStream::connect(Endpoint{c.host, c.port}, kProbeTimeout);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

Bottle& add_pair_list(Bottle& b, const std::string& key) {
  Bottle& l = b.addList();
  l.addString(key);
  return l;
}

// An "old" reply (serversql's line replies) as the lines yarpserver writes: each sub-list's text
// without quotes, each string as it is, then the terminator.
std::string old_reply_lines(const Bottle& reply) {
  std::string out;
  for (std::size_t i = 1; i < reply.size(); ++i) {
    const Value& v = reply.get(i);
    std::string text = v.isList() ? without_quotes(v.asList()->toString())
                                  : (v.isString() ? v.asString() : v.toString());
    if (!text.empty()) out += text + "\r\n";
  }
  return out + "*** end of message\r\n";
}

}  // namespace

NameServer::NameServer(NameServerOptions opts)
    : opts_(std::move(opts)), subscriptions_(std::make_unique<Subscriptions>()) {}
NameServer::~NameServer() { stop(); }

void NameServer::start() {
  port_.setRawCarrierHandler([this](TcpStream& s) {
    const std::string peer = s.remote().host;
    try {
      s.skip(4);  // "VER ": the rest of "NAME_SERVER ", never checked (§1.5)
      for (;;) {
        std::string line = s.read_line(65536);
        s.write(replyText(line, peer));
        if (!s.wait_readable()) return;  // the client closes first
        s.skip(12);                      // the next line's "NAME_SERVER " prefix
      }
    } catch (const ConnectionClosed&) {
    } catch (const TimeoutError&) {
    }
  });
  port_.setHandler([this](Message& msg, Bottle* reply) {
    const Bottle cmd = Bottle::fromBinary(msg.object, port_.options().dialect);
    Bottle r = apply(cmd, msg.remote_host);
    if (!reply) return;
    reply->clear();
    if (r.get(0).toString() != "old") {
      *reply = std::move(r);
      return;
    }
    // As yarpserver (NameServerConnectionHandler): line replies go back as raw text lines and
    // the terminator, on text and binary connections alike (`yarp clean` prints the gc line).
    msg.raw_reply = old_reply_lines(r);
  });
  PortOptions po;
  po.bind_address = opts_.ip;
  po.port_number = opts_.port;
  po.register_name = false;
  po.allow_outputs = false;
  po.timeout = std::chrono::milliseconds(60000);
  port_.open(opts_.name_space, po);
  const Contact self = port_.contact();
  {
    std::lock_guard<std::mutex> lk(m_);
    registry_ = std::make_unique<NameRegistry>(self.port + kFirstSocketOffset,
                                               self.port + kLastSocketOffset);
    registry_->add(self);
    subscriptions_->announce(self.name, 1);
  }
  if (persistent()) {
    std::vector<NameRegistry::Saved> saved;
    try {
      saved = load_port_database(opts_.port_db);
    } catch (const std::exception& e) {
      port_.close();
      throw std::runtime_error(std::string("port database: ") + e.what());
    }
    std::lock_guard<std::mutex> lk(m_);
    for (NameRegistry::Saved& r : saved) {
      if (r.contact.name == self.name) continue;  // this server registers itself afresh
      const std::string name = r.contact.name;
      if (!registry_->add(std::move(r.contact))) continue;
      for (auto& [key, values] : r.properties)
        registry_->set_property(name, key, std::move(values));
    }
    log_debug(opts_.name_space + ": " + std::to_string(saved.size()) + " registrations from " +
              opts_.port_db);
  }
  {
    std::lock_guard<std::mutex> lk(work_m_);
    stopping_ = false;
  }
  worker_ = std::thread([this] { connect_worker(); });
  if (persistent()) maintenance_ = std::thread([this] { maintenance_worker(); });
}

void NameServer::stop() {
  {
    std::lock_guard<std::mutex> lk(work_m_);
    stopping_ = true;
  }
  work_cv_.notify_all();
  maintenance_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (maintenance_.joinable()) maintenance_.join();
  port_.close();
}

void NameServer::maintenance_worker() {
  // Registrations restored from the database whose ports died meanwhile are stale.
  if (const std::size_t n = collect_garbage())
    log_warn(opts_.name_space + ": removed " + std::to_string(n) + " registration" +
             (n == 1 ? "" : "s") + " of ports that are gone (from " + opts_.port_db + ")");
  std::unique_lock<std::mutex> lk(work_m_);
  for (;;) {
    maintenance_cv_.wait_for(lk, kSavePeriod, [&] { return stopping_; });
    const bool stop = stopping_;
    lk.unlock();
    save_if_dirty();
    if (stop) return;
    lk.lock();
  }
}

void NameServer::save_if_dirty() {
  std::vector<NameRegistry::Saved> records;
  {
    std::lock_guard<std::mutex> lk(m_);
    if (!dirty_) return;
    dirty_ = false;
    records = registry_->records();
  }
  try {
    save_port_database(opts_.port_db, records);
    save_failed_ = false;
  } catch (const std::exception& e) {
    if (!save_failed_) log_warn(opts_.name_space + ": port database not saved: " + e.what());
    save_failed_ = true;
    std::lock_guard<std::mutex> lk(m_);
    dirty_ = true;  // tried again at the next period
  }
}

std::size_t NameServer::collect_garbage() {
  std::vector<Contact> candidates;
  {
    std::lock_guard<std::mutex> lk(m_);
    if (!registry_) return 0;  // not started (or stopped): nothing registered
    const std::string self = port_.contact().name;
    for (const Contact& c : registry_->list())
      if (c.name != self && c.carrier != "topic") candidates.push_back(c);
  }
  // Probed outside the lock: a port on a host that does not answer costs kProbeTimeout.
  std::vector<Contact> dead;
  for (const Contact& c : candidates)
    if (!accepts_connections(c)) dead.push_back(c);
  std::size_t removed = 0;
  std::lock_guard<std::mutex> lk(m_);
  for (const Contact& d : dead) {
    // Only if nobody registered the name again meanwhile.
    const std::optional<Contact> now = registry_->find(d.name);
    if (!now || now->host != d.host || now->port != d.port) continue;
    unregister_locked(d.name);
    ++removed;
    dirty_ = true;
  }
  return removed;
}

NameServerAddress NameServer::address() const {
  Contact c = port_.contact();
  return {c.host, c.port, "yarp"};
}

void NameServer::connect_worker() {
  for (;;) {
    Connection c;
    {
      std::unique_lock<std::mutex> lk(work_m_);
      work_cv_.wait(lk, [&] { return stopping_ || !work_.empty(); });
      if (stopping_) return;
      c = std::move(work_.front());
      work_.pop_front();
    }
    const ParsedName dest = parse_port_name(c.dest_full);
    const std::string src = parse_port_name(c.src_full).port;
    NameClient nc(address());
    nc.setTimeout(std::chrono::milliseconds(3000));
    try {
      // An existing output to the same name is replaced: after a restart it is a dead one.
      AdminResult r = connect_ports(nc, src, dest.port, dest.carrier);
      if (!r.ok) {
        log_warn(opts_.name_space + ": persistent connection " + src + " -> " + dest.port +
                 " not made: " + r.message);
      }
    } catch (const std::exception& e) {
      log_warn(opts_.name_space + ": persistent connection " + src + " -> " + dest.port +
               " not made: " + e.what());
    }
  }
}

std::optional<Contact> NameServer::live_holder(const Bottle& cmd, std::size_t first) {
  const std::string name = arg(cmd, first + 1);
  if (name.empty() || name == "..." || name[0] == '=') return std::nullopt;  // anonymous
  std::optional<Contact> held;
  {
    std::lock_guard<std::mutex> lk(m_);
    if (!registry_) return std::nullopt;
    held = registry_->find(name);
  }
  if (!held || held->carrier == "topic" || held->name == port_.contact().name) return std::nullopt;
  // The same address again (a port re-registering itself) is no takeover.
  if (arg(cmd, first + 3) == held->host && arg(cmd, first + 4) == std::to_string(held->port))
    return std::nullopt;
  if (!accepts_connections(*held)) return std::nullopt;  // gone: its name is free
  return held;
}

Bottle NameServer::apply(const Bottle& cmd, const std::string& peer) {
  std::vector<Connection> todo;
  Bottle reply;
  {
    // gc and the takeover check probe ports, so they run before the lock is taken.
    std::size_t first = cmd.get(0).toString() == "NAME_SERVER" ? 1 : 0;
    if (cmd.get(first).toString() == "bot") ++first;
    const std::string key = cmd.get(first).toString();
    if (key == "gc") {
      const std::size_t n = collect_garbage();
      if (n) log_debug(opts_.name_space + ": gc removed " + std::to_string(n) + " registrations");
    } else if (key == "register") {
      if (const std::optional<Contact> held = live_holder(cmd, first)) {
        const std::string why = "registration of " + held->name + " refused: a live port holds " +
                                "it at " + held->host + ":" + std::to_string(held->port) +
                                " (unregister it first to replace it)";
        log_warn(opts_.name_space + ": " + why + " (request from " + peer + ")");
        reply.addString("old");
        reply.addString("*** " + why);
        return reply;
      }
    }
  }
  {
    std::lock_guard<std::mutex> lk(m_);
    if (!registry_) return Bottle::fromString("old");
    reply = apply_locked(cmd, peer, todo);
  }
  if (!todo.empty()) {
    {
      std::lock_guard<std::mutex> lk(work_m_);
      for (Connection& c : todo) work_.push_back(std::move(c));
    }
    work_cv_.notify_one();
  }
  return reply;
}

Bottle NameServer::apply_locked(Bottle cmd, const std::string& peer,
                                std::vector<Connection>& todo) {
  Bottle reply;
  // yarpserver asks the subscriber first, with the command as it came (ComposedNameService).
  if (apply_subscriber(cmd, reply, todo)) return reply;
  reply.clear();
  bool bottle_mode = false;
  if (cmd.get(0).toString() == "NAME_SERVER") cmd = cmd.tail();
  if (cmd.get(0).asString() == "bot") {
    bottle_mode = true;
    cmd = cmd.tail();
  }
  apply_names(std::move(cmd), peer, bottle_mode, reply, todo);
  return reply;
}

bool NameServer::apply_subscriber(const Bottle& cmd, Bottle& reply, std::vector<Connection>& todo) {
  const std::string tag = cmd.get(0).asString();
  auto queue = [&](const std::vector<Subscriptions::Action>& actions) {
    for (const auto& a : actions) todo.push_back({a.src_full, a.dest_full});
  };
  if (tag == "subscribe") {
    const std::string src = arg(cmd, 1), dest = arg(cmd, 2), mode = arg(cmd, 3);
    if (!dest.empty()) {
      queue(subscriptions_->subscribe(src, dest, mode));
      reply.addVocab32("ok");
      return true;
    }
    reply.addString("subscriptions");
    for (const auto& w : subscriptions_->list(parse_port_name(src).port)) {
      Bottle& b = reply.addList();
      b.addString("subscription");
      add_pair_list(b, "src").addString(w.src_full);
      add_pair_list(b, "dest").addString(w.dest_full);
      if (!w.mode.empty()) add_pair_list(b, "mode").addString(w.mode);
      const bool src_topic = subscriptions_->is_topic(w.src);
      const bool dest_topic = subscriptions_->is_topic(w.dest);
      if (src_topic || dest_topic) {
        Bottle& t = add_pair_list(b, "topic");
        t.addInt32(src_topic);
        t.addInt32(dest_topic);
      }
    }
    return true;
  }
  if (tag == "unsubscribe") {
    const bool ok = subscriptions_->unsubscribe(arg(cmd, 1), arg(cmd, 2));
    reply.addVocab32(ok ? "ok" : "fail");
    return ok;
  }
  if (tag == "announce") {
    const std::string name = arg(cmd, 1);
    const int activity = cmd.get(2).isInteger() ? (cmd.get(2).asInt64() ? 1 : 0) : 1;
    // Only registered ports can be live; a stale announce of a closed port does nothing.
    if (activity == 0 || registry_->find(name)) queue(subscriptions_->announce(name, activity));
    reply.addVocab32("ok");
    return true;
  }
  if (tag == "topic") {
    if (cmd.size() >= 2) {
      subscriptions_->set_topic(arg(cmd, 1), true);
      reply.addVocab32("ok");
      return true;
    }
    for (const std::string& t : subscriptions_->topics()) reply.addString(t);
    return true;
  }
  if (tag == "untopic") {
    subscriptions_->set_topic(arg(cmd, 1), false);
    reply.addVocab32("ok");
    return true;
  }
  if (tag == "type") {  // message-type registry of topics: not kept
    reply.addVocab32("fail");
    return true;
  }
  return false;
}

void NameServer::add_query(const std::string& name, bool bottle_mode, bool nested,
                           Bottle& reply) const {
  if (reply.empty() && !bottle_mode) reply.addString("old");
  Bottle& q = bottle_mode && !nested ? reply : reply.addList();
  const std::optional<Contact> c = registry_->find(name);
  if (c) {
    if (!bottle_mode) {
      for (const char* w : {"registration", "name"}) q.addString(w);
      q.addString(c->name);
      q.addString("ip");
      q.addString(c->host);
      q.addString("port");
      q.addInt32(c->port);
      q.addString("type");
      q.addString(c->carrier);
    } else {
      q.addString("port");
      add_pair_list(q, "name").addString(c->name);
      add_pair_list(q, "ip").addString(c->host);
      add_pair_list(q, "port_number").addInt32(c->port);
      add_pair_list(q, "carrier").addString(c->carrier);
    }
  } else if (bottle_mode) {
    q.addString("port");
    Bottle& e = q.addList();
    e.addString("error");
    e.addInt32(-2);
    e.addString("port not known");
  }
}

void NameServer::add_get(const std::string& name, const std::string& key, bool bottle_mode,
                         Bottle& reply) const {
  if (!bottle_mode && reply.empty()) reply.addString("old");
  const auto values = registry_->property(name, key);
  if (!values) return;  // unknown port: yarpserver's cmdGet gives up here
  if (!bottle_mode) {
    Bottle& q = reply.addList();
    for (const std::string& w :
         {std::string("port"), name, std::string("property"), key, std::string("=")})
      q.addString(w);
    for (const std::string& v : *values) q.addString(v);
  } else {
    for (const std::string& v : *values) {
      Bottle parsed = Bottle::fromString(v);
      if (parsed.size() == 1) {
        reply.add(parsed.get(0));
      } else {
        reply.addString(v);
      }
    }
  }
}

void NameServer::unregister_locked(const std::string& name) {
  subscriptions_->announce(name, -1);
  registry_->remove(name);
}

void NameServer::apply_names(Bottle cmd, const std::string& peer, bool bottle_mode, Bottle& reply,
                             std::vector<Connection>& todo) {
  (void)todo;
  const std::string key = cmd.get(0).asString();
  const std::string name = arg(cmd, 1);
  const Contact self = port_.contact();
  if (key == "register" || key == "unregister" || key == "set") dirty_ = true;
  if (key == "register") {
    if (registry_->find(name)) unregister_locked(name);
    reply.clear();
    reply.addString("old");
    Contact c;
    c.name = name;
    c.carrier = arg(cmd, 2);
    if (c.carrier.empty() || c.carrier == "...") c.carrier = "tcp";
    c.host = arg(cmd, 3);
    if (c.host.empty() || c.host == "...") {
      if (c.carrier == "topic") {
        c.host = self.host;
      } else {
        c.host = peer.empty() || peer == "..." ? "localhost" : peer;
      }
    }
    c.port = cmd.get(4).asInt32();  // "..." or absent: 0, allocated below
    if (c.port <= 0 && c.carrier == "topic") c.port = self.port;
    std::optional<Contact> added = registry_->add(c);
    if (!added) {
      log_warn(opts_.name_space + ": ran out of port numbers registering " + name +
               " (run `yarp clean` to remove dead ports)");
      return;  // "old" alone: the client sees no registration
    }
    add_query(added->name, bottle_mode, false, reply);
  } else if (key == "unregister") {
    unregister_locked(name);
    reply.addString("old");
    add_query(name, bottle_mode, false, reply);
  } else if (key == "query") {
    add_query(name, bottle_mode, false, reply);
  } else if (key == "list" || key == "runners") {
    reply.addString(bottle_mode ? "ports" : "old");
    for (const Contact& c : registry_->list(key == "list" ? name : "")) {
      if (key == "runners") {
        const auto v = registry_->property(c.name, "yarprun");
        if (!v || std::find(v->begin(), v->end(), "true") == v->end()) continue;
      }
      add_query(c.name, bottle_mode, true, reply);
    }
  } else if (key == "set") {
    if (!bottle_mode) reply.addString("old");
    std::vector<std::string> values;
    for (std::size_t i = 3; i < cmd.size(); ++i) values.push_back(cmd.get(i).toString());
    const std::string property = cmd.get(2).toString();
    if (!registry_->set_property(name, property, std::move(values))) return;
    add_get(name, property, bottle_mode, reply);
  } else if (key == "get") {
    add_get(name, cmd.get(2).toString(), bottle_mode, reply);
  } else if (key == "check") {
    reply.addString("old");
    const std::string property = cmd.get(2).toString(), value = cmd.get(3).toString();
    const auto values = registry_->property(name, property);
    if (!values) return;
    Bottle& q = reply.addList();
    for (const std::string& w : {std::string("port"), name, std::string("property"), property,
                                 std::string("value"), value, std::string("present")})
      q.addString(w);
    q.addString(std::find(values->begin(), values->end(), value) != values->end() ? "true"
                                                                                  : "false");
  } else if (key == "route") {
    reply.addString("old");
    const std::string to = arg(cmd, 2);
    Bottle& q = reply.addList();
    for (const std::string& w :
         {std::string("port"), name, std::string("route"), to, std::string("="), "tcp:/" + to})
      q.addString(w);
  } else if (key == "gc") {
    reply.addString("old");
    reply.addList().addString("garbage collection done.");
  } else if (key == "help") {
    if (!bottle_mode) {
      reply.addString("old");
      reply.addString("Here are some ways to use the name server:");
    }
    for (const char* l :
         {"+ help", "+ list [$prefix]", "+ register $portname",
          "+ register $portname $carrier $ipAddress $portNumber",
          "  (if you want a field set automatically, write '...')", "+ unregister $portname",
          "+ query $portname", "+ set $portname $property $value", "+ get $portname $property",
          "+ check $portname $property", "+ route $port1 $port2", "+ runners",
          "  (to get a list of the yarprun ports)"})
      reply.addString(l);
  } else {
    reply.addString("old");  // not understood: the terminator alone
  }
}

std::string NameServer::replyText(std::string_view line, const std::string& peer) {
  Bottle reply;
  try {
    reply = apply(Bottle::fromString(line), peer);
  } catch (const ParseError& e) {
    log_warn(opts_.name_space + ": malformed name-server request: " + e.what());
    reply = Bottle::fromString("old");
  }
  if (reply.get(0).toString() != "old") {
    // A Bottle reply ([ok], bot ...) is one line; its "[" or text ends the client's read.
    return reply.toString() + "\r\n";
  }
  return old_reply_lines(reply);
}

}  // namespace vtloc::ports
