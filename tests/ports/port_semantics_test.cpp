// Port, BufferedPort and RPC semantics in one process over loopback (no name server).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/point_cloud.h"
#include "vtloc/ports/port.h"
#include "vtloc/ports/rpc.h"

using namespace vtloc::ports;
using namespace std::chrono_literals;

namespace {
PortOptions local() {
  PortOptions o;
  o.register_name = false;
  return o;
}
template <typename P>
Contact contact_of(P& p) {
  return p.core().contact();
}
Bottle numbered(int i) {
  Bottle b;
  b.addString("msg");
  b.addInt32(i);
  return b;
}
}  // namespace

TEST(PortSemantics, WriteWithoutOutputsSucceeds) {
  Port w;
  w.open("/w", local());
  EXPECT_TRUE(w.write(numbered(1)));
}

TEST(PortSemantics, PortIsLosslessAndOrdered) {
  Port r;
  r.open("/r", local());
  Port w;
  w.open("/w", local());
  ASSERT_TRUE(w.addOutput(contact_of(r)));
  std::thread writer([&] {
    for (int i = 0; i < 300; ++i) ASSERT_TRUE(w.write(numbered(i)));
  });
  for (int i = 0; i < 300; ++i) {
    Bottle b;
    ASSERT_TRUE(r.read(b));
    ASSERT_EQ(b.get(1).asInt32(), i);
  }
  writer.join();
}

TEST(PortSemantics, ManyOutputsEachGetEverything) {
  std::vector<std::unique_ptr<BufferedPort<Bottle>>> readers;
  Port w;
  w.open("/w", local());
  for (int k = 0; k < 3; ++k) {
    readers.push_back(std::make_unique<BufferedPort<Bottle>>());
    readers.back()->setStrict();
    readers.back()->open("/r" + std::to_string(k), local());
    ASSERT_TRUE(w.addOutput(contact_of(*readers.back())));
  }
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(w.write(numbered(i)));
  for (auto& r : readers)
    for (int i = 0; i < 50; ++i) {
      Bottle* b = r->read();
      ASSERT_NE(b, nullptr);
      EXPECT_EQ(b->get(1).asInt32(), i);
    }
  EXPECT_EQ(w.core().outputCount(), 3u);
}

TEST(PortSemantics, BufferedReaderKeepsOnlyTheNewest) {
  BufferedPort<Bottle> r;
  r.open("/r", local());
  BufferedPort<Bottle> w;
  w.open("/w", local());
  ASSERT_TRUE(w.addOutput(contact_of(r)));
  for (int i = 0; i < 100; ++i) {
    w.prepare() = numbered(i);
    w.writeStrict();  // each one is delivered (and acked) before the next
  }
  w.waitForWrite();
  Bottle* b = r.read(false);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->get(1).asInt32(), 99);
  EXPECT_EQ(r.read(false), nullptr);
}

TEST(PortSemantics, StrictReaderLosesNothingWithinItsBound) {
  PortOptions o = local();
  o.max_pending = 4;
  BufferedPort<Bottle> r;
  r.setStrict();
  r.open("/r", o);
  Port w;
  w.open("/w", local());
  ASSERT_TRUE(w.addOutput(contact_of(r)));
  std::thread writer([&] {
    for (int i = 0; i < 40; ++i) ASSERT_TRUE(w.write(numbered(i)));
  });
  std::size_t max_pending = 0;
  for (int i = 0; i < 40; ++i) {
    std::this_thread::sleep_for(1ms);  // a slow reader
    max_pending = std::max(max_pending, r.getPendingReads());
    Bottle* b = r.read();
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->get(1).asInt32(), i);
  }
  writer.join();
  EXPECT_LE(max_pending, 4u);
}

TEST(PortSemantics, SlowReaderDoesNotBlockBufferedWriter) {
  Port stuck;  // never read: its connection thread waits forever in the hand-off
  stuck.open("/stuck", local());
  std::atomic<int> last{-1};
  BufferedPort<Bottle> fast;
  fast.open("/fast", local());
  fast.useCallback([&](Bottle& b) { last = b.get(1).asInt32(); });
  BufferedPort<Bottle> w;
  w.open("/w", local());
  ASSERT_TRUE(w.addOutput(contact_of(stuck)));
  ASSERT_TRUE(w.addOutput(contact_of(fast)));
  // write() must keep returning although one output never acks; a message that found the
  // fast output still busy is skipped for it, so it is written again until it arrives.
  for (int i = 0; i < 20; ++i) {
    while (last.load() < i) {
      w.prepare() = numbered(i);
      w.write();
      std::this_thread::sleep_for(1ms);
    }
  }
  EXPECT_EQ(last.load(), 19);
  w.close();
  stuck.close();
}

TEST(PortSemantics, DeadReaderIsDroppedOthersContinue) {
  auto r1 = std::make_unique<BufferedPort<Bottle>>();
  r1->setStrict();
  r1->open("/r1", local());
  BufferedPort<Bottle> r2;
  r2.setStrict();
  r2.open("/r2", local());
  Port w;
  w.open("/w", local());
  ASSERT_TRUE(w.addOutput(contact_of(*r1)));
  ASSERT_TRUE(w.addOutput(contact_of(r2)));
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(w.write(numbered(i)));
  r1.reset();  // the reader goes away mid-stream
  for (int i = 10; i < 30; ++i) w.write(numbered(i));
  EXPECT_EQ(w.core().outputCount(), 1u);
  for (int i = 0; i < 30; ++i) {
    Bottle* b = r2.read();
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->get(1).asInt32(), i);
  }
}

TEST(PortSemantics, EnvelopesCarrySequenceAndTime) {
  BufferedPort<Bottle> r;
  r.setStrict();
  r.open("/r", local());
  BufferedPort<Bottle> w;
  w.open("/w", local());
  w.setAutoStamp(true);
  ASSERT_TRUE(w.addOutput(contact_of(r)));
  for (int i = 0; i < 3; ++i) {
    w.prepare() = numbered(i);
    w.writeStrict();
  }
  for (int i = 0; i < 3; ++i) {
    ASSERT_NE(r.read(), nullptr);
    Stamp s;
    ASSERT_TRUE(r.getEnvelope(s));
    EXPECT_EQ(s.seq, i);
    EXPECT_GT(s.time, 1e9);
  }
}

TEST(PortSemantics, PointCloudThroughBufferedPort) {
  BufferedPort<PointCloudXYZ> r;
  r.setStrict();
  r.open("/cloud:i", local());
  BufferedPort<PointCloudXYZ> w;
  w.open("/cloud:o", local());
  ASSERT_TRUE(w.addOutput(contact_of(r)));
  PointCloudXYZ& c = w.prepare();
  c.width = 5000;
  for (int i = 0; i < 5000; ++i) c.points.push_back({float(i), float(-i), 0.5f});
  w.writeStrict();
  PointCloudXYZ* got = r.read();
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(*got, c);
}

TEST(PortSemantics, RpcRequestReplyAndReadReplyApi) {
  RpcServer s1;
  s1.setHandler([](const Bottle& req, Bottle& reply) {
    reply.addString("sum");
    reply.addInt32(req.get(0).asInt32() + req.get(1).asInt32());
  });
  s1.open("/sum", local());
  RpcClient c;
  c.open("/client", local());
  ASSERT_TRUE(c.connect(s1.port().core().contact()));
  Bottle reply;
  ASSERT_TRUE(c.write(Bottle::fromString("2 40"), reply));
  EXPECT_EQ(reply.toString(), "sum 42");

  RpcServer s2;  // read()/reply() instead of a handler
  s2.open("/manual", local());
  std::thread t([&] {
    Bottle req;
    ASSERT_TRUE(s2.read(req));
    Bottle out;
    out.addString("got");
    out.append(req);
    s2.reply(out);
  });
  RpcClient c2;
  c2.open("/client2", local());
  ASSERT_TRUE(c2.connect(s2.port().core().contact()));
  ASSERT_TRUE(c2.write(Bottle::fromString("x"), reply));
  EXPECT_EQ(reply.toString(), "got x");
  t.join();
  // A second output is refused.
  std::string why;
  EXPECT_FALSE(c2.port().addOutput(s1.port().core().contact(), Carrier::tcp, &why));
  EXPECT_EQ(why, "RPC output already connected");
}

TEST(PortSemantics, RpcTimeoutFailsAndDropsTheConnection) {
  std::atomic<bool> release{false};
  RpcServer s;
  s.setHandler([&](const Bottle&, Bottle& reply) {
    while (!release) std::this_thread::sleep_for(5ms);
    reply.addString("late");
  });
  s.open("/slow", local());
  RpcClient c;
  c.open("/client", local());
  c.setTimeout(200ms);
  ASSERT_TRUE(c.connect(s.port().core().contact()));
  Bottle reply;
  std::string why;
  EXPECT_FALSE(c.write(Bottle::fromString("hi"), reply, &why));
  EXPECT_NE(why.find("timed out"), std::string::npos) << why;
  EXPECT_EQ(c.port().core().outputCount(), 0u);
  release = true;
  // It reconnects on the next request.
  EXPECT_TRUE(c.write(Bottle::fromString("again"), reply, &why)) << why;
  EXPECT_EQ(reply.toString(), "late");
}

TEST(PortSemantics, OversizeMessageIsDroppedAndTheConnectionKept) {
  PortOptions small = local();
  small.max_message_bytes = 1000;
  BufferedPort<Bottle> r;
  r.setStrict();
  r.open("/r", small);
  Port w;
  w.open("/w", local());
  ASSERT_TRUE(w.addOutput(contact_of(r)));
  const std::uint64_t dropped = oversize_messages_dropped();
  Bottle big;
  big.addBlob(std::string(5000, 'x'));
  EXPECT_TRUE(w.write(big));  // acknowledged, and discarded
  EXPECT_EQ(w.core().outputCount(), 1u) << "the connection was lost with the message";
  ASSERT_TRUE(w.write(numbered(7)));  // the same connection carries the next one
  Bottle* b = r.read();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->get(1).asInt32(), 7);
  EXPECT_EQ(r.read(false), nullptr);  // the big one never arrived
  EXPECT_EQ(oversize_messages_dropped(), dropped + 1);

  // A request that waits for a reply gets a [fail] saying why.
  RpcServer server;
  server.setHandler([](const Bottle& q, Bottle& reply) { reply = q; });
  server.open("/small-rpc", small);
  RpcClient client;
  client.open("/client", local());
  ASSERT_TRUE(client.connect(server.port().core().contact()));
  Bottle reply;
  ASSERT_TRUE(client.write(big, reply));
  EXPECT_EQ(reply.get(0).asString(), "fail") << reply.toString();
  EXPECT_NE(reply.get(1).asString().find("exceeds the limit of 1000"), std::string::npos)
      << reply.toString();
  ASSERT_TRUE(client.write(numbered(8), reply));
  EXPECT_EQ(reply.get(1).asInt32(), 8);
}

// YARP's VectorBase::read refuses a zero-length vector, so an empty Vector, Matrix or cloud is
// never sent: the reader's first message is the next non-empty one.
TEST(PortSemantics, EmptyVectorMatrixAndCloudAreNotSent) {
  BufferedPort<Vector> rv;
  rv.setStrict();
  rv.open("/v:i", local());
  Port w;
  w.open("/v:o", local());
  ASSERT_TRUE(w.addOutput(contact_of(rv)));
  EXPECT_FALSE(w.write(Vector{}));
  EXPECT_FALSE(w.write(Matrix{}));
  ASSERT_TRUE(w.write(Vector{{7.0}}));
  Vector* got = rv.read();
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got->values, std::vector<double>{7.0});

  BufferedPort<PointCloudXYZ> rc;
  rc.setStrict();
  rc.open("/c:i", local());
  BufferedPort<PointCloudXYZ> wc;
  wc.open("/c:o", local());
  ASSERT_TRUE(wc.addOutput(contact_of(rc)));
  wc.prepare() = PointCloudXYZ{};
  wc.writeStrict();
  wc.prepare() = PointCloudXYZ{1, 1, true, {{1, 2, 3}}};
  wc.writeStrict();
  wc.waitForWrite();
  PointCloudXYZ* c = rc.read();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->points.size(), 1u);
  EXPECT_EQ(rc.getPendingReads(), 0u);
}

TEST(PortSemantics, VectorAndMatrixThroughTextAndBinaryCarriers) {
  BufferedPort<Vector> rv;
  rv.setStrict();
  rv.open("/v:i", local());
  Port w;
  w.open("/v:o", local());
  // Over text_ack a Vector travels as Bottle text and is read back as a Vector.
  ASSERT_TRUE(w.addOutput(contact_of(rv), Carrier::text_ack));
  Vector v{{1.0, -2.5, 1e-3}};
  ASSERT_TRUE(w.write(v));
  Vector* got = rv.read();
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(*got, v);

  BufferedPort<Matrix> rm;
  rm.setStrict();
  rm.open("/m:i", local());
  Port wm;
  wm.open("/m:o", local());
  ASSERT_TRUE(wm.addOutput(contact_of(rm), Carrier::fast_tcp));
  Matrix m{2, 2, {1, 2, 3, 4}};
  ASSERT_TRUE(wm.write(m));
  Matrix* gm = rm.read();
  ASSERT_NE(gm, nullptr);
  EXPECT_EQ(*gm, m);
}

TEST(PortSemantics, BindAddressDefaultsToLoopback) {
  ::unsetenv("YARP_IP");
  // No name server, or one on loopback: 127.0.0.1 (vtloc-server's default).
  EXPECT_EQ(default_bind_address(std::nullopt), "127.0.0.1");
  EXPECT_EQ(default_bind_address(NameServerAddress{"127.0.0.1", 10000}), "127.0.0.1");
  EXPECT_EQ(default_bind_address(NameServerAddress{"localhost", 10000}), "127.0.0.1");
  Port p;
  p.open("/bind", local());
  EXPECT_EQ(p.core().contact().host, "127.0.0.1");
  PortOptions bad = local();
  bad.bind_address = "not-an-ip";
  Port q;
  EXPECT_THROW(q.open("/bad", bad), std::invalid_argument);
  EXPECT_THROW(q.open("no-slash", local()), std::runtime_error);
}

// As YARP's PortCoreInputUnit: a new connection from the same rooted sender replaces the older
// input (a writer that restarted leaves no stale connection behind); other senders stay.
TEST(PortSemantics, NewConnectionFromTheSameSenderReplacesTheOlder) {
  BufferedPort<Bottle> r;
  r.setStrict();
  r.open("/r", local());
  Port first;
  first.open("/same", local());
  ASSERT_TRUE(first.addOutput(contact_of(r)));
  ASSERT_TRUE(first.write(numbered(1)));
  ASSERT_EQ(r.read()->get(1).asInt32(), 1);
  Port other;
  other.open("/other", local());
  ASSERT_TRUE(other.addOutput(contact_of(r)));
  Port second;
  second.open("/same", local());
  ASSERT_TRUE(second.addOutput(contact_of(r)));
  ASSERT_TRUE(second.write(numbered(2)));
  ASSERT_EQ(r.read()->get(1).asInt32(), 2);
  for (int i = 0; i < 400 && r.core().inputCount() != 2; ++i) std::this_thread::sleep_for(5ms);
  EXPECT_EQ(r.core().inputCount(), 2u) << "the older /same input is still there";
  EXPECT_FALSE(first.write(numbered(3))) << "the replaced connection still delivers";
  ASSERT_TRUE(other.write(numbered(4)));
  EXPECT_EQ(r.read()->get(1).asInt32(), 4);
  EXPECT_EQ(r.read(false), nullptr);
}
