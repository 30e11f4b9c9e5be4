#include "vtloc/ports/admin_client.h"

#include "text_bottle_reader.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/port_auth.h"
#include "vtloc/ports/protocol.h"
#include "vtloc/ports/tcp_stream.h"

namespace vtloc::ports {

namespace {
constexpr std::size_t kMaxAdminReplyBytes = 16u << 20;  // a port's admin reply (its connections)
}  // namespace

Bottle admin_request(const Contact& c, const Bottle& cmd, std::chrono::milliseconds timeout) {
  auto s = connect_authenticated({c.host, c.port}, timeout);
  s->set_timeout(timeout);
  s->write(carrier_magic(Carrier::text_ack) + "admin\r\n");
  s->read_line(1000);  // Welcome admin
  s->write("a\r\n" + cmd.toString() + "\r\n");
  const std::string text = read_text_bottle(*s, kMaxAdminReplyBytes);
  std::string ack = s->read_line(1000);
  if (ack != "<ACK>") throw ProtocolError("admin reply from " + c.name + " lacks <ACK>");
  s->close();
  return Bottle::fromString(text);
}

namespace {

std::optional<Contact> lookup(const NameClient& nc, const std::string& name, AdminResult& r) {
  try {
    auto c = nc.query(name);
    if (!c) r.message = "port " + name + " is not registered";
    return c;
  } catch (const std::exception& e) {
    r.message = e.what();
    return std::nullopt;
  }
}

AdminResult from_reply(const Bottle& reply) {
  AdminResult r;
  const Value& v0 = reply.get(0);
  std::string text = reply.get(1).asString();
  // Success: int32 0; legacy fallback: a first string starting with A(dded) or R(emoved).
  r.ok =
      (v0.isInt32() && v0.asInt32() == 0) || (v0.isString() && !v0.asString().empty() &&
                                              (v0.asString()[0] == 'A' || v0.asString()[0] == 'R'));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  r.message = text.empty() ? reply.toString() : text;
  return r;
}

}  // namespace

AdminResult connect_ports(const NameClient& nc, const std::string& src, const std::string& dst,
                          const std::string& carrier) {
  AdminResult r;
  auto a = lookup(nc, src, r);
  if (!a) return r;
  auto b = lookup(nc, dst, r);
  if (!b) return r;
  std::string via = carrier.empty() ? b->carrier : carrier;
  Bottle cmd;
  cmd.addVocab32("add");
  cmd.addString(via + ":/" + dst);
  try {
    return from_reply(admin_request(*a, cmd));
  } catch (const std::exception& e) {
    r.message = "cannot reach " + src + ": " + e.what();
    return r;
  }
}

AdminResult disconnect_ports(const NameClient& nc, const std::string& src, const std::string& dst) {
  AdminResult r;
  auto a = lookup(nc, src, r);
  if (!a) return r;
  Bottle cmd;
  cmd.addVocab32("del");
  cmd.addString(dst);
  try {
    return from_reply(admin_request(*a, cmd));
  } catch (const std::exception& e) {
    r.message = "cannot reach " + src + ": " + e.what();
    return r;
  }
}

std::optional<std::string> connection_carrier(const NameClient& nc, const std::string& src,
                                              const std::string& dst) {
  AdminResult r;
  auto a = lookup(nc, src, r);
  if (!a) return std::nullopt;
  Bottle cmd;
  cmd.addVocab32("list");
  cmd.addVocab32("out");
  cmd.addString(dst);
  Bottle reply;
  try {
    reply = admin_request(*a, cmd);
  } catch (const std::exception&) {
    return std::nullopt;  // SRC unreachable, as an unreachable name server above: not connected
  }
  const Value& c = reply.find("carrier");
  if (c.isNull()) return std::nullopt;
  return c.asString();
}

}  // namespace vtloc::ports
