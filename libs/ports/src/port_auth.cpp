#include "vtloc/ports/port_auth.h"

#include <openssl/evp.h>
#include <openssl/hmac.h>

#include <algorithm>
#include <random>

#include "vtloc/ports/errors.h"
#include "vtloc/ports/ini_parser.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/resource_finder.h"

namespace vtloc::ports {

namespace {

using Nonce = std::array<char, kAuthNonceSize>;

Nonce fresh_nonce() {
  // Not a simulation draw: a nonce must be unpredictable, so it comes from the system's entropy
  // (as YARP's, from std::random_device), never from a seeded generator.
  static thread_local std::random_device entropy;
  Nonce n;
  for (char& c : n) c = static_cast<char>(entropy() & 0xff);
  return n;
}

std::string_view view(const Nonce& n) { return {n.data(), n.size()}; }
std::string_view view(const AuthDigest& d) {
  return {reinterpret_cast<const char*>(d.data()), d.size()};
}

void send(TcpStream& s, const Nonce& n, const AuthDigest& d) { s.write(view(n), view(d)); }

void receive(TcpStream& s, Nonce& n, AuthDigest& d) {
  s.read_exact(n.data(), n.size());
  s.read_exact(reinterpret_cast<char*>(d.data()), d.size());
}

// Compared in constant time: the digest's bytes must not leak through the comparison's time.
bool same(const AuthDigest& a, const AuthDigest& b) {
  std::uint8_t diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<std::uint8_t>(a[i] ^ b[i]);
  return diff == 0;
}

std::string joined(std::initializer_list<const Nonce*> nonces) {
  std::string out;
  for (const Nonce* n : nonces) out.append(n->data(), n->size());
  return out;
}

}  // namespace

AuthDigest hmac_sha256(std::string_view key, std::string_view data) {
  AuthDigest out{};
  unsigned int length = 0;
  if (!HMAC(EVP_sha256(), key.data(), static_cast<int>(key.size()),
            reinterpret_cast<const unsigned char*>(data.data()), data.size(), out.data(),
            &length) ||
      length != out.size())
    throw std::runtime_error("HMAC-SHA256 failed");
  return out;
}

std::string PortAuth::key_from_file(const std::filesystem::path& file, std::string* why) {
  const IniProperty ini = parse_ini_file(file);
  const IniEntry* group = ini.lookup("AUTH");
  if (!group || !group->group) {
    if (why) *why = "no [AUTH] group in " + file.string();
    return {};
  }
  const IniEntry* key = group->group->lookup("key");
  if (!key || key->values.size() == 0 || key->values.get(0).toString().empty()) {
    if (why) *why = "no key in the [AUTH] group of " + file.string();
    return {};
  }
  const Value& v = key->values.get(0);
  return v.isString() ? v.asString() : v.toString();
}

const PortAuth& PortAuth::process() {
  static const PortAuth auth = [] {
    const std::string file = find_yarp_file("auth.conf");
    if (file.empty()) return PortAuth();
    std::string why;
    std::string key;
    try {
      key = key_from_file(file, &why);
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (key.empty()) {
      log_warn("port authentication disabled: " + why);
      return PortAuth();
    }
    log_debug("port authentication enabled (" + file + ")");
    return PortAuth(std::move(key));
  }();
  return auth;
}

void PortAuth::accepting(TcpStream& s) const {
  if (!enabled()) return;
  const Nonce n1 = fresh_nonce();
  send(s, n1, hmac_sha256(key_, view(n1)));
  Nonce n2;
  AuthDigest d2;
  receive(s, n2, d2);
  if (!same(d2, hmac_sha256(key_, joined({&n1, &n2}))))
    throw ProtocolError("authentication failed: the peer does not have this network's key");
  const Nonce n3 = fresh_nonce();
  send(s, n3, hmac_sha256(key_, joined({&n1, &n2, &n3})));
}

void PortAuth::connecting(TcpStream& s) const {
  if (!enabled()) return;
  Nonce n1;
  AuthDigest d1;
  receive(s, n1, d1);
  if (!same(d1, hmac_sha256(key_, view(n1))))
    throw ProtocolError("authentication failed: the port does not have this network's key");
  const Nonce n2 = fresh_nonce();
  send(s, n2, hmac_sha256(key_, joined({&n1, &n2})));
  Nonce n3;
  AuthDigest d3;
  receive(s, n3, d3);
  if (!same(d3, hmac_sha256(key_, joined({&n1, &n2, &n3}))))
    throw ProtocolError("authentication failed: the port does not have this network's key");
}

std::unique_ptr<TcpStream> connect_authenticated(const Endpoint& to, TcpStream::Duration timeout) {
  std::unique_ptr<TcpStream> s = TcpStream::connect(to, timeout);
  const PortAuth& auth = PortAuth::process();
  if (auth.enabled()) {
    // YARP gives the exchange 2 s; a peer without authentication never sends the first nonce.
    const TcpStream::Duration before = s->timeout();
    const TcpStream::Duration limit{2000};
    s->set_timeout(timeout.count() > 0 && timeout < limit ? timeout : limit);
    try {
      auth.connecting(*s);
    } catch (const ProtocolError& e) {
      throw ProtocolError(to.to_string() + ": " + e.what());
    }
    s->set_timeout(before);
  }
  return s;
}

}  // namespace vtloc::ports
