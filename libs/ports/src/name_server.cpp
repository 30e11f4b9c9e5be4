#include "vtloc/ports/name_server.h"

#include <algorithm>
#include <set>

#include "vtloc/ports/errors.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/tcp_stream.h"

namespace vtloc::ports {
namespace {

// An argument as plain text (names, hosts and numbers alike); "" when absent or "...".
std::string arg(const Bottle& b, std::size_t i) {
  const Value& v = b.get(i);
  std::string s = v.isString() ? v.asString() : v.toString();
  return s == "..." ? std::string() : s;
}

}  // namespace

NameServer::NameServer(NameServerOptions opts) : opts_(std::move(opts)) {}
NameServer::~NameServer() { stop(); }

void NameServer::start() {
  port_.setRawCarrierHandler([this](TcpStream& s) { serveLines(s); });
  port_.setHandler([this](Message& msg, Bottle* reply) {
    Bottle cmd = Bottle::fromBinary(msg.object, port_.options().dialect);
    if (cmd.get(0).asString() == "NAME_SERVER") cmd = cmd.tail();
    bool bot = cmd.get(0).asString() == "bot";
    if (bot) cmd = cmd.tail();
    Reply r = handle(cmd, "127.0.0.1");
    if (!reply) return;
    if (bot && cmd.get(0).asString() == "query") {
      std::lock_guard<std::mutex> lk(m_);
      auto it = records_.find(arg(cmd, 1));
      if (it != records_.end()) {
        const Contact& c = it->second.contact;
        *reply = Bottle::fromString("port (name " + quote_if_needed(c.name) + ") (ip " +
                                    quote_if_needed(c.host) + ") (port_number " +
                                    std::to_string(c.port) + ") (carrier " + c.carrier + ")");
      }
      return;
    }
    for (auto& l : r.lines) reply->addString(l);
  });
  PortOptions po;
  po.bind_address = opts_.ip;
  po.port_number = opts_.port;
  po.register_name = false;
  po.allow_outputs = false;
  po.timeout = std::chrono::milliseconds(60000);
  port_.open(opts_.name_space, po);
  std::lock_guard<std::mutex> lk(m_);
  Contact self = port_.contact();
  records_[self.name].contact = self;
}

void NameServer::stop() { port_.close(); }

NameServerAddress NameServer::address() const {
  Contact c = port_.contact();
  return {c.host, c.port, "yarp"};
}

int NameServer::allocatePort() {
  std::set<int> used;
  for (auto& [n, r] : records_) used.insert(r.contact.port);
  int p = port_.contact().port + 2;
  while (used.count(p) && p < 65535) ++p;
  return p;
}

std::string NameServer::propertyLine(const std::string& name, const std::string& key) {
  std::string line = "port " + name + " property " + key + " =";
  auto it = records_.find(name);
  if (it != records_.end()) {
    auto p = it->second.props.find(key);
    if (p != it->second.props.end())
      for (auto& v : p->second) line += " " + v;
  }
  return line;
}

NameServer::Reply NameServer::handle(const Bottle& cmd, const std::string& peer) {
  const std::string op = cmd.get(0).asString();
  const std::string name = arg(cmd, 1);
  Reply r;
  std::lock_guard<std::mutex> lk(m_);
  if (op == "register" && !name.empty()) {
    Contact c;
    c.name = name;
    c.carrier = arg(cmd, 2).empty() ? "tcp" : arg(cmd, 2);
    c.host = arg(cmd, 3).empty() ? (peer.empty() ? "localhost" : peer) : arg(cmd, 3);
    c.port = std::atoi(arg(cmd, 4).c_str());
    records_.erase(name);  // an existing record is silently replaced
    if (c.port <= 0) c.port = allocatePort();
    records_[name].contact = c;
    r.lines.push_back(c.registrationLine());
  } else if (op == "unregister") {
    records_.erase(name);
  } else if (op == "query") {
    auto it = records_.find(name);
    if (it != records_.end()) r.lines.push_back(it->second.contact.registrationLine());
  } else if (op == "list") {
    for (auto& [n, rec] : records_) r.lines.push_back(rec.contact.registrationLine());
  } else if (op == "set" && !name.empty() && cmd.size() >= 3) {
    std::vector<std::string> values;
    for (std::size_t i = 3; i < cmd.size(); ++i) values.push_back(arg(cmd, i));
    std::sort(values.begin(), values.end());
    auto it = records_.find(name);
    if (it != records_.end()) it->second.props[arg(cmd, 2)] = values;
    r.lines.push_back(propertyLine(name, arg(cmd, 2)));
  } else if (op == "get" && cmd.size() >= 3) {
    r.lines.push_back(propertyLine(name, arg(cmd, 2)));
  } else if (op == "check" && cmd.size() >= 4) {
    bool present = false;
    auto it = records_.find(name);
    if (it != records_.end()) {
      auto p = it->second.props.find(arg(cmd, 2));
      if (p != it->second.props.end())
        present = std::count(p->second.begin(), p->second.end(), arg(cmd, 3)) > 0;
    }
    r.lines.push_back("port " + name + " property " + arg(cmd, 2) + " value " + arg(cmd, 3) +
                      " present " + (present ? "true" : "false"));
  } else if (op == "announce") {
    r.lines.push_back("[ok]");
    r.terminator = false;
  } else if (op == "bot" && arg(cmd, 1) == "query") {
    auto it = records_.find(arg(cmd, 2));
    if (it != records_.end()) {
      const Contact& c = it->second.contact;
      r.lines.push_back("port (name \"" + c.name + "\") (ip \"" + c.host + "\") (port_number " +
                        std::to_string(c.port) + ") (carrier " + c.carrier + ")");
    }
    r.terminator = false;
  } else if (op == "help") {
    r.lines.push_back("Here are some ways to use the name server:");
    for (const char* l :
         {"register $portname [$carrier $ipAddress $portNumber]", "unregister $portname",
          "query $portname", "list", "set $portname $property $value...", "get $portname $property",
          "check $portname $property $value"})
      r.lines.push_back(std::string("   NAME_SERVER ") + l);
  }
  return r;
}

std::string NameServer::replyText(std::string_view line, const std::string& peer) {
  Reply r;
  try {
    Bottle cmd = Bottle::fromString(line);
    if (cmd.get(0).asString() == "NAME_SERVER") cmd = cmd.tail();
    r = handle(cmd, peer);
  } catch (const ParseError& e) {
    log_warn(opts_.name_space + ": malformed name-server request: " + e.what());
  }
  std::string out;
  for (auto& l : r.lines) out += l + "\r\n";
  if (r.terminator) out += "*** end of message\r\n";
  return out;
}

void NameServer::serveLines(TcpStream& s) {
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
}

}  // namespace vtloc::ports
