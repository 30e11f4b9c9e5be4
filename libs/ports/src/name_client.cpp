#include "vtloc/ports/name_client.h"

#include <sstream>

#include "vtloc/ports/errors.h"
#include "vtloc/ports/port_auth.h"
#include "vtloc/ports/tcp_stream.h"

namespace vtloc::ports {

std::string Contact::registrationLine() const {
  return "registration name " + name + " ip " + host + " port " + std::to_string(port) + " type " +
         carrier;
}

std::optional<Contact> Contact::fromRegistration(std::string_view line) {
  std::istringstream in{std::string(line)};
  std::vector<std::string> tok;
  for (std::string t; in >> t;) tok.push_back(t);
  if (tok.size() < 9 || tok[0] != "registration") return std::nullopt;
  Contact c;
  c.name = tok[2];
  c.host = tok[4];
  c.port = std::atoi(tok[6].c_str());
  c.carrier = tok[8];
  return c;
}

NameServerAddress NameClient::server() const { return server_ ? *server_ : find_name_server(); }

std::vector<std::string> NameClient::command(std::string_view line, bool bottle_mode) const {
  NameServerAddress s = server();
  Endpoint ep{s.host, s.port};
  std::unique_ptr<TcpStream> stream;
  try {
    stream = connect_authenticated(ep, timeout_);
  } catch (const std::exception& e) {
    throw std::runtime_error("name server at " + ep.to_string() + " is not reachable (" + e.what() +
                             ")");
  }
  stream->set_timeout(timeout_);
  std::string out = "NAME_SERVER ";
  out += line;
  out += bottle_mode ? "\r\n" : "\n";
  stream->write(out);
  std::vector<std::string> lines;
  for (;;) {
    std::string l;
    try {
      l = stream->read_line();
    } catch (const ConnectionClosed&) {
      break;  // a server that closes first: take what we have
    }
    if (l.size() > 1 && l[0] == '*') {
      // "*** end of message", or vtloc-server's reason for a refusal, which ends it too.
      if (l.rfind("*** end of message", 0) != 0) lines.push_back(l);
      break;
    }
    lines.push_back(l);
    if (l.size() > 1 && l[0] == '[') break;
  }
  stream->close();  // the client closes, never the server
  return lines;
}

std::optional<Contact> NameClient::query(std::string_view name) const {
  if (name == yarp_namespace()) {
    NameServerAddress s = server();
    return Contact{std::string(name), s.host, s.port, "tcp"};
  }
  for (const std::string& l : command("query " + std::string(name)))
    if (auto c = Contact::fromRegistration(l)) return c;
  return std::nullopt;
}

Contact NameClient::registerName(const Contact& c) const {
  std::string line = "register " + c.name;
  if (c.valid()) line += " " + c.carrier + " " + c.host + " " + std::to_string(c.port);
  std::string said;
  for (const std::string& l : command(line, true)) {
    if (auto r = Contact::fromRegistration(l)) return *r;
    if (l.rfind("*** ", 0) == 0) said = ": " + l.substr(4);  // vtloc-server's reason
  }
  throw std::runtime_error("name server did not register " + c.name + said);
}

void NameClient::unregisterName(std::string_view name) const {
  command("unregister " + std::string(name));
}

void NameClient::set_property(std::string_view name, std::string_view key,
                              const std::vector<std::string>& values) const {
  std::string line = "set " + std::string(name) + " " + std::string(key);
  for (const std::string& v : values) line += " " + v;
  command(line, true);
}

void NameClient::announce(std::string_view name) const { command("announce " + std::string(name)); }

void NameClient::subscribe(std::string_view src, std::string_view dest,
                           std::string_view carrier) const {
  // YarpNameSpace::connectTopic: a carrier rides on the destination's name ("tcp:/dest").
  const std::string to =
      carrier.empty() ? std::string(dest) : std::string(carrier) + ":" + std::string(dest);
  command("subscribe " + std::string(src) + " " + to);
}

void NameClient::unsubscribe(std::string_view src, std::string_view dest) const {
  command("unsubscribe " + std::string(src) + " " + std::string(dest));
}

std::vector<Contact> NameClient::list() const {
  std::vector<Contact> out;
  for (const std::string& l : command("list"))
    if (auto c = Contact::fromRegistration(l)) out.push_back(*c);
  return out;
}

}  // namespace vtloc::ports
