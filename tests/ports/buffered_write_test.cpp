// BufferedPort's direct write path: a posted message is written from the writer's thread as far
// as the socket takes it, the rest in the background, and its ack is read by the next write.
// These cases force the partial-write and owed-ack paths and compare what arrives, byte for
// byte, with what was sent.
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <thread>

#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/port.h"

using namespace vtloc::ports;

namespace {
PortOptions local() {
  PortOptions o;
  o.register_name = false;
  return o;
}
// A Bottle of about `bytes` bytes whose content depends on `tag` (so a mixed-up or torn
// message cannot compare equal).
Bottle big(int tag, std::size_t bytes) {
  Bottle b;
  b.addInt32(tag);
  std::string s(bytes, '\0');
  for (std::size_t i = 0; i < bytes; ++i) s[i] = static_cast<char>('a' + (i * 7 + tag) % 26);
  b.addString(s);
  return b;
}

// A Port reader whose handler blocks until released: its connection stops reading, so the
// writer's socket fills up.
struct GatedReader {
  Port port;
  std::mutex m;
  std::condition_variable cv;
  bool open_gate = false;
  std::vector<Bottle> got;
  GatedReader() {
    port.setReader([this](const Message& msg, Bottle*) {
      Bottle b = Bottle::fromBinary(msg.object, default_dialect());
      std::unique_lock<std::mutex> lk(m);
      cv.wait(lk, [&] { return open_gate; });
      got.push_back(std::move(b));
      cv.notify_all();
    });
    port.open("/gated", local());
  }
  void release() {
    std::lock_guard<std::mutex> lk(m);
    open_gate = true;
    cv.notify_all();
  }
  void wait_for(std::size_t n) {
    std::unique_lock<std::mutex> lk(m);
    cv.wait(lk, [&] { return got.size() >= n; });
  }
};
}  // namespace

TEST(BufferedWrite, StalledReaderDoesNotBlockLargeWritesAndGetsThemWhole) {
  GatedReader r;
  BufferedPort<Bottle> w;
  w.open("/w", local());
  ASSERT_TRUE(w.addOutput(r.port.core().contact()));
  // 8 MB does not fit in the loopback socket buffers: the first write returns with the
  // remainder left to the background; the reader then blocks before acking, and later writes
  // must skip (not wait).
  const Bottle first = big(1, 8u << 20);
  w.prepare() = first;
  w.write();
  for (int i = 0; i < 5; ++i) {
    std::string bytes = big(2 + i, 1000).toBinary(default_dialect());
    EXPECT_EQ(w.core().writeBackground(std::make_shared<const std::string>(bytes), "", false), 0u);
  }
  r.release();
  const Bottle second = big(9, 3000);
  w.prepare() = second;
  w.writeStrict();  // waits for the first (remainder and ack), then sends
  w.waitForWrite();
  r.wait_for(2);
  ASSERT_EQ(r.got.size(), 2u);
  EXPECT_EQ(r.got[0], first);
  EXPECT_EQ(r.got[1], second);
}

TEST(BufferedWrite, StrictWritesOfMixedSizesArriveInOrderAndWhole) {
  for (Carrier carrier : {Carrier::tcp, Carrier::fast_tcp}) {
    PortOptions o = local();
    o.max_pending = 3;
    BufferedPort<Bottle> r;
    r.setStrict();
    r.open("/r", o);
    BufferedPort<Bottle> w;
    w.open("/w", local());
    ASSERT_TRUE(w.addOutput(r.core().contact(), carrier));
    std::vector<Bottle> sent;
    for (int i = 0; i < 40; ++i) sent.push_back(big(i, i % 5 == 0 ? (1u << 20) + i : 50 + i));
    std::thread writer([&] {
      for (const Bottle& b : sent) {
        w.prepare() = b;
        w.writeStrict();
      }
      w.waitForWrite();
    });
    for (std::size_t i = 0; i < sent.size(); ++i) {
      Bottle* b = r.read();
      ASSERT_NE(b, nullptr);
      EXPECT_EQ(*b, sent[i]) << "message " << i << " carrier " << carrier_name(carrier);
    }
    writer.join();
    EXPECT_EQ(r.read(false), nullptr);
  }
}

TEST(BufferedWrite, NonStrictWritesAfterAnAckArriveWithoutWaiting) {
  // Back-to-back non-strict writes: each either goes out (the previous ack has arrived) or is
  // skipped; whatever the reader receives is a sent message, in order, and the last strict one
  // always arrives.
  BufferedPort<Bottle> r;
  r.setStrict();
  r.open("/r", local());
  BufferedPort<Bottle> w;
  w.open("/w", local());
  ASSERT_TRUE(w.addOutput(r.core().contact()));
  for (int i = 0; i < 2000; ++i) {
    w.prepare() = big(i, 60);
    w.write();
  }
  w.prepare() = big(5000, 60);
  w.writeStrict();
  w.waitForWrite();
  int last = -1;
  for (;;) {
    Bottle* b = r.read();
    ASSERT_NE(b, nullptr);
    const int tag = b->get(0).asInt32();
    EXPECT_GT(tag, last);
    EXPECT_EQ(*b, big(tag, 60));
    last = tag;
    if (tag == 5000) break;
  }
}

TEST(BufferedWrite, CloseWithAStalledReaderMidMessageReturns) {
  GatedReader r;
  {
    BufferedPort<Bottle> w;
    w.open("/w", local());
    ASSERT_TRUE(w.addOutput(r.port.core().contact()));
    w.prepare() = big(1, 8u << 20);
    w.write();
    w.close();  // gives up on the remainder instead of hanging
  }
  r.release();
  r.port.close();
  // Whatever was delivered is the message whole (never a torn one).
  for (const Bottle& b : r.got) EXPECT_EQ(b, big(1, 8u << 20));
}
