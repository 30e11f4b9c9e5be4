#pragma once
// YARP's optional port authentication (yarp::os::impl::AuthHMAC, used by TcpFace): off unless
// an auth.conf with an [AUTH] group and a `key` is found (find_yarp_file). When on, every TCP
// connection starts, before any protocol byte, with a 3-way HMAC-SHA256 exchange of 8-byte
// nonces, each message being nonce (8 bytes) then digest (32 bytes):
//   accepting side -> connecting side: n1, HMAC(key, n1)
//   connecting side -> accepting side: n2, HMAC(key, n1 n2)
//   accepting side -> connecting side: n3, HMAC(key, n1 n2 n3)
// Each side checks the digests it receives; a peer without the key is dropped before it can
// send a command (name server included: it is a port like the others).
#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "vtloc/ports/tcp_stream.h"

namespace vtloc::ports {

inline constexpr std::size_t kAuthNonceSize = 8;
inline constexpr std::size_t kAuthDigestSize = 32;
using AuthDigest = std::array<std::uint8_t, kAuthDigestSize>;

/// HMAC-SHA256 (RFC 2104 with SHA-256, OpenSSL's).
AuthDigest hmac_sha256(std::string_view key, std::string_view data);

class PortAuth {
 public:
  PortAuth() = default;  // off
  explicit PortAuth(std::string key) : key_(std::move(key)) {}

  /// This process's: from the auth.conf found when first asked (as YARP, once per process).
  static const PortAuth& process();
  /// The key of an auth.conf: "" (off, with the reason in `why`) when the file has no [AUTH]
  /// group or no key; throws ConfigError when it cannot be parsed.
  static std::string key_from_file(const std::filesystem::path& file, std::string* why = nullptr);

  bool enabled() const { return !key_.empty(); }
  /// YARP's authSource: this side accepted the connection and speaks first. Throws
  /// ProtocolError when the peer's digest is wrong (or TimeoutError / ConnectionClosed).
  void accepting(TcpStream& s) const;
  /// YARP's authDest: this side connected.
  void connecting(TcpStream& s) const;

 private:
  std::string key_;
};

/// TcpStream::connect, then the process's authentication as the connecting side (when on),
/// within `timeout`.
std::unique_ptr<TcpStream> connect_authenticated(const Endpoint& to, TcpStream::Duration timeout);

}  // namespace vtloc::ports
