// Hostile peers against a port (issue 14): a declared length alone does not allocate it, and a
// peer that trickles its handshake or a message is dropped at its deadline.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "fixture.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/protocol.h"
#include "vtloc/ports/tcp_stream.h"

using namespace vtloc::ports;
using namespace std::chrono_literals;
using vtloc::test::YarpEnv;

namespace {

// This process's resident set (the port under test lives here), in bytes.
std::size_t resident_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stoul(line.substr(6)) * 1024;
  return 0;
}

// A tcp-carrier sender that completed the handshake with `port`.
std::unique_ptr<TcpStream> handshake(int port, const std::string& name) {
  auto s = TcpStream::connect({"127.0.0.1", port}, 2000ms);
  s->set_timeout(2000ms);
  s->write(carrier_magic(Carrier::tcp) + encode_sender_name(name));
  EXPECT_TRUE(is_header_reply(s->read_exact(8)));
  return s;
}

// True once the port has closed `s` (EOF or reset), waiting at most `limit`.
bool closed_by_port(TcpStream& s, std::chrono::milliseconds limit) {
  s.set_timeout(limit);
  try {
    for (;;) s.read_exact(1);  // the port sends nothing more: only EOF ends this
  } catch (const ConnectionClosed&) {
    return true;
  } catch (const TimeoutError&) {
    return false;
  }
}

// A well-behaved sender's message `text` reaches `in`.
void expect_served(int port, BufferedPort<Bottle>& in, const std::string& text) {
  auto s = handshake(port, "/well-behaved");
  const std::string object = Bottle::fromString(text).toBinary();
  const FramedMessage f = frame_message(encode_port_command('d'), object);
  s->write(f.head, f.body);
  Bottle* got = in.read();
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got->toString(), text);
}

// Sends `bytes` one per 100 ms; true when the port dropped the connection (while sending, or
// within 2 s after the last byte).
bool trickle_until_dropped(TcpStream& s, const std::string& bytes) {
  try {
    for (char c : bytes) {
      s.write(std::string_view(&c, 1));
      std::this_thread::sleep_for(100ms);
    }
  } catch (const ConnectionClosed&) {
    return true;
  }
  return closed_by_port(s, 2000ms);
}

}  // namespace

// 20 senders each declare a 60 MB message and send none of it: before the fix the port
// allocated and zeroed each buffer at once (1.2 GB resident); now it grows with what arrives.
TEST_F(YarpEnv, DeclaredLengthsAloneDoNotAllocate) {
  BufferedPort<Bottle> in;
  in.open("/in", port_options());
  const std::size_t before = resident_bytes();
  std::vector<std::unique_ptr<TcpStream>> peers;
  for (int k = 0; k < 20; ++k) {
    peers.push_back(handshake(in.core().contact().port, "/liar" + std::to_string(k)));
    peers.back()->write(encode_index({60u << 20}));  // then nothing
  }
  std::this_thread::sleep_for(500ms);  // the port's threads have read the headers
  const std::size_t grown = resident_bytes() - std::min(before, resident_bytes());
  std::printf("20 declared 60 MB messages: resident set +%.1f MB\n", grown / 1e6);
  EXPECT_LT(grown, 64u << 20);
}

// A handshake at one byte per 100 ms never completes within the port's handshake deadline, and
// a message trickled the same way is dropped at the message deadline; each per-read timeout
// alone (2 s here) would have let both run forever.
TEST_F(YarpEnv, TricklingPeersAreDroppedAtTheirDeadline) {
  PortOptions o = port_options();
  o.handshake_timeout = 800ms;
  o.message_timeout = 800ms;
  BufferedPort<Bottle> in;
  in.open("/in", o);
  const int port = in.core().contact().port;
  {
    auto s = TcpStream::connect({"127.0.0.1", port}, 2000ms);
    EXPECT_TRUE(
        trickle_until_dropped(*s, carrier_magic(Carrier::tcp) + encode_sender_name("/slow-hello")));
  }
  {
    auto s = handshake(port, "/slow-message");
    const std::string object = Bottle::fromString("a message sent a byte at a time").toBinary();
    const FramedMessage f = frame_message(encode_port_command('d'), object);
    EXPECT_TRUE(trickle_until_dropped(*s, f.head + std::string(f.body)));
  }
  expect_served(port, in, "on time");  // the port still serves a well-behaved sender
}

namespace {
std::size_t open_descriptors() {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) ++n;
  return n;
}
}  // namespace

// A crowd of idle peers: beyond max_inputs a connection is closed on arrival (counted), and the
// descriptors of connections that ended are released at once, not when the next one arrives.
TEST_F(YarpEnv, ConnectionsAreCappedAndReleasedAtOnce) {
  PortOptions o = port_options();
  o.max_inputs = 8;
  BufferedPort<Bottle> in;
  in.open("/in", o);
  const int port = in.core().contact().port;
  const std::size_t baseline = open_descriptors();
  std::vector<std::unique_ptr<TcpStream>> admitted;
  for (int k = 0; k < 8; ++k) admitted.push_back(handshake(port, "/idle" + std::to_string(k)));
  for (int k = 0; k < 4; ++k) {  // over the cap: closed by the port before any handshake
    auto s = TcpStream::connect({"127.0.0.1", port}, 2000ms);
    EXPECT_TRUE(closed_by_port(*s, 2000ms)) << k;
  }
  EXPECT_EQ(in.core().refusedInputs(), 4u);
  admitted.clear();  // the peers leave
  bool released = false;
  for (int i = 0; i < 100 && !released; ++i) {
    released = open_descriptors() <= baseline + 2;
    if (!released) std::this_thread::sleep_for(20ms);
  }
  EXPECT_TRUE(released) << open_descriptors() << " descriptors open, " << baseline
                        << " before the peers came";
  expect_served(port, in, "served");  // admitted again once the others have gone
}
