// YARP's port authentication: HMAC-SHA256 against RFC 4231's vectors, auth.conf parsing, and the
// 3-way exchange over loopback (matching keys pass both ways, a wrong key fails on both sides).
#include "vtloc/ports/port_auth.h"

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "vtloc/ports/errors.h"

namespace vtloc::ports {
namespace {

std::string hex(const AuthDigest& d) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::uint8_t b : d) {
    out.push_back(digits[b >> 4]);
    out.push_back(digits[b & 15]);
  }
  return out;
}

TEST(PortAuth, HmacSha256MatchesRfc4231) {
  // Test case 1: key 0x0b x 20, "Hi There"; test case 2: "Jefe".
  EXPECT_EQ(hex(hmac_sha256(std::string(20, '\x0b'), "Hi There")),
            "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
  EXPECT_EQ(hex(hmac_sha256("Jefe", "what do ya want for nothing?")),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
}

TEST(PortAuth, KeyFromAuthConf) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("vtloc-auth-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ok.conf") << "[AUTH]\nkey \"my_secret_key\"\n";
  std::ofstream(dir / "nogroup.conf") << "key abc\n";
  std::ofstream(dir / "nokey.conf") << "[AUTH]\nsecret abc\n";
  EXPECT_EQ(PortAuth::key_from_file(dir / "ok.conf"), "my_secret_key");
  std::string why;
  EXPECT_EQ(PortAuth::key_from_file(dir / "nogroup.conf", &why), "");
  EXPECT_NE(why.find("no [AUTH] group"), std::string::npos) << why;
  EXPECT_EQ(PortAuth::key_from_file(dir / "nokey.conf", &why), "");
  EXPECT_NE(why.find("no key"), std::string::npos) << why;
  std::filesystem::remove_all(dir);
}

// Runs `accepting` with `a` and `connecting` with `c` over a loopback connection; returns what
// each side threw ("" when it passed).
std::pair<std::string, std::string> exchange(const PortAuth& a, const PortAuth& c) {
  TcpListener listener("127.0.0.1", 0);
  std::string accept_error;
  std::thread acceptor([&] {
    try {
      auto s = listener.accept();
      s->set_timeout(std::chrono::milliseconds(3000));
      a.accepting(*s);
    } catch (const std::exception& e) {
      accept_error = e.what();
    }
  });
  std::string connect_error;
  try {
    auto s = TcpStream::connect({"127.0.0.1", listener.port()}, std::chrono::milliseconds(3000));
    s->set_timeout(std::chrono::milliseconds(3000));
    c.connecting(*s);
  } catch (const std::exception& e) {
    connect_error = e.what();
  }
  acceptor.join();
  return {accept_error, connect_error};
}

TEST(PortAuth, ThreeWayExchange) {
  const auto [a_ok, c_ok] = exchange(PortAuth("lab key"), PortAuth("lab key"));
  EXPECT_EQ(a_ok, "");
  EXPECT_EQ(c_ok, "");
  // A wrong key: the connecting side sees the first digest fail and leaves; the accepting side
  // never gets a valid reply.
  const auto [a_bad, c_bad] = exchange(PortAuth("lab key"), PortAuth("guess"));
  EXPECT_NE(c_bad.find("authentication failed"), std::string::npos) << c_bad;
  EXPECT_FALSE(a_bad.empty());
}

TEST(PortAuth, FirstMessageIsNonceThenItsDigest) {
  // The accepting side's first 40 bytes, checked by hand: 8 bytes of nonce, then
  // HMAC-SHA256(key, nonce) (the layout of YARP's AuthHMAC::send_hmac).
  TcpListener listener("127.0.0.1", 0);
  std::thread acceptor([&] {
    try {
      auto s = listener.accept();
      s->set_timeout(std::chrono::milliseconds(2000));
      PortAuth("k").accepting(*s);
    } catch (const std::exception&) {
    }
  });
  auto s = TcpStream::connect({"127.0.0.1", listener.port()}, std::chrono::milliseconds(3000));
  s->set_timeout(std::chrono::milliseconds(3000));
  const std::string first = s->read_exact(kAuthNonceSize + kAuthDigestSize);
  const AuthDigest expected = hmac_sha256("k", first.substr(0, kAuthNonceSize));
  EXPECT_EQ(first.substr(kAuthNonceSize),
            std::string(reinterpret_cast<const char*>(expected.data()), expected.size()));
  s->close();
  acceptor.join();
}

}  // namespace
}  // namespace vtloc::ports
