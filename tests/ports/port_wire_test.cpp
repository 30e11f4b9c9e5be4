// Our ports driven with the exact bytes stock YARP tools send (protocol reference §8 C, D, E
// and §2.9), over loopback sockets. No name server: ports are reached by contact.
#include <gtest/gtest.h>

#include "hex.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/byte_order.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/port.h"
#include "vtloc/ports/rpc.h"
#include "vtloc/ports/tcp_stream.h"

using namespace vtloc::ports;
using namespace std::chrono_literals;
using vtloc::ports::test::hex;
using vtloc::ports::test::to_hex;

namespace {

PortOptions local() {
  PortOptions o;
  o.register_name = false;
  o.dialect = Dialect::yarp4;
  o.timeout = 5000ms;
  return o;
}

std::unique_ptr<TcpStream> dial(const PortCore& core) {
  auto s = TcpStream::connect({"127.0.0.1", core.contact().port}, 2000ms);
  s->set_timeout(5000ms);
  return s;
}

std::string idx(int a, int b) {
  return hex("59 41 0A 00 00 00 52 50 02 01 FF FF FF FF FF FF FF FF") +
         hex(to_hex(std::string(reinterpret_cast<const char*>(&a), 4))) +
         hex(to_hex(std::string(reinterpret_cast<const char*>(&b), 4))) + hex("00 00 00 00");
}

const std::string kAck = hex("59 41 00 00 00 00 52 50");

}  // namespace

TEST(PortWire, YarpWriteToOurInput) {
  BufferedPort<Bottle> in;
  in.setStrict();
  in.open("/in", local());
  auto s = dial(in.core());
  s->write(hex("59 41 E4 1E 00 00 52 50 03 00 00 00 2F 77 00"));
  std::string reply = s->read_exact(8);
  EXPECT_EQ(to_hex(reply.substr(0, 2)), "59 41");
  EXPECT_EQ(get_i32(reply.data() + 2), in.core().contact().port);
  s->write(idx(8, 26) +
           hex("00 00 00 00 7E 44 00 01 04 01 00 00 02 00 00 00 05 00 00 00 68 65 6C 6C "
               "6F 05 00 00 00 77 6F 72 6C 64"));
  EXPECT_EQ(to_hex(s->read_exact(8)), to_hex(kAck));
  s->write(idx(8, 24) +
           hex("00 00 00 00 7E 44 00 01 14 01 00 00 02 00 00 00 00 00 00 00 00 00 F8 3F "
               "00 00 00 00 00 00 04 40"));
  EXPECT_EQ(to_hex(s->read_exact(8)), to_hex(kAck));
  s->write(
      hex("59 41 0A 00 00 00 52 50 01 01 FF FF FF FF FF FF FF FF 0A 00 00 00 00 00 00 00 02 00 "
          "00 00 7E 00 00 01 71 00"));
  EXPECT_EQ(to_hex(s->read_exact(8)), to_hex(kAck));
  Bottle* b = in.read();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->toString(), "hello world");
  b = in.read();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->get(0).asFloat64(), 1.5);
  EXPECT_EQ(b->get(1).asFloat64(), 2.5);
}

TEST(PortWire, TextAndTextAckCarriers) {
  BufferedPort<Bottle> in;
  in.setStrict();
  in.open("/in", local());
  {
    auto s = dial(in.core());
    s->write("CONNECT /w\r\n");
    EXPECT_EQ(s->read_line(), "Welcome /w");
    s->write("D\r\nhello text\r\nq\r\n");
  }
  Bottle* b = in.read();  // before the next connection: the two would race
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->toString(), "hello text");
  {
    auto s = dial(in.core());
    s->write("CONNACK /w\r\n");
    EXPECT_EQ(s->read_line(), "Welcome /w");
    s->write("D\r\nhello (ack\r\n more)\r\n");  // a Bottle continues while ( is open
    EXPECT_EQ(s->read_line(), "<ACK>");
    s->write("q\r\n");
    EXPECT_EQ(s->read_line(), "<ACK>");
  }
  b = in.read();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->toString(), "hello (ack more)");
}

TEST(PortWire, YarpRpcToOurServer) {
  RpcServer server;
  server.setHandler([](const Bottle& req, Bottle& reply) {
    if (req.get(0).asString() == "quit") {
      reply.addVocab32("bye");
    } else {
      reply = req;
    }
  });
  server.open("/mod/rpc", local());
  auto s = dial(server.port().core());
  s->write(hex("59 41 E4 1E 00 00 52 50 09 00 00 00 61 6E 6F 6E 5F 72 70 63 00"));
  s->read_exact(8);
  // (cap) "hello" 1 from yarp rpc, echoed.
  std::string hello =
      hex("00 01 00 00 02 00 00 00 04 00 00 00 05 00 00 00 68 65 6C 6C 6F 01 00 00 00 01 00 00 00");
  s->write(idx(8, 29) + hex("00 00 00 00 7E 64 00 01") + hello);
  EXPECT_EQ(to_hex(s->read_exact(hello.size())), to_hex(hello));
  EXPECT_EQ(to_hex(s->read_exact(8)), to_hex(kAck));
  s->write(idx(8, 16) +
           hex("00 00 00 00 7E 64 00 01 04 01 00 00 01 00 00 00 04 00 00 00 71 75 69 74"));
  EXPECT_EQ(to_hex(s->read_exact(12)), "09 01 00 00 01 00 00 00 62 79 65 00");
  EXPECT_EQ(to_hex(s->read_exact(8)), to_hex(kAck));
}

TEST(PortWire, TelnetRpcAndAdminOverTextAck) {
  RpcServer server;
  server.setHandler([](const Bottle&, Bottle& reply) { reply.addVocab32("bye"); });
  server.open("/mod/rpc", local());
  auto s = dial(server.port().core());
  s->write("CONNACK /telnet\r\n");
  EXPECT_EQ(s->read_line(), "Welcome /telnet");
  s->write("d\r\nquitting now\r\n");
  EXPECT_EQ(s->read_line(), "[bye]");
  EXPECT_EQ(s->read_line(), "<ACK>");

  auto a = dial(server.port().core());
  a->write(hex("43 4F 4E 4E 41 43 4B 20 61 64 6D 69 6E 0D 0A"));  // CONNACK admin
  EXPECT_EQ(to_hex(a->read_exact(15)), "57 65 6C 63 6F 6D 65 20 61 64 6D 69 6E 0D 0A");
  a->write("a\r\n[ver]\r\n");
  EXPECT_EQ(a->read_line(), "[ver] 1 2 3");
  EXPECT_EQ(a->read_line(), "<ACK>");
  a->write("a\r\n[list] [in] \"/telnet\"\r\n");
  EXPECT_EQ(a->read_line(), "(from \"/telnet\") (to \"/mod/rpc\") (carrier text_ack)");
  EXPECT_EQ(a->read_line(), "<ACK>");
  a->write("a\r\n[add] \"tcp://r\"\r\n");  // RPC servers take no outputs
  EXPECT_EQ(a->read_line(), "-1 \"Outputs not allowed\\r\\n\"");
  EXPECT_EQ(a->read_line(), "<ACK>");
  a->write("a\r\n[bogus]\r\n");
  EXPECT_EQ(a->read_line(), "[fail] \"send [help] for list of valid commands\"");
  EXPECT_EQ(a->read_line(), "<ACK>");
}

// An RFModule's replies over a text carrier, as YARP's RFModuleRespondHandler::read writes them
// (each Bottle written in text mode is its text and CR LF, BufferedConnectionWriter::appendLine):
// a reply headed by [many] (or the string "many") one line per item after the head, a list item as
// its contents; an empty reply writes nothing; any other reply one line. A port that is not an
// RFModule's writes every reply as one line, [many] included.
TEST(PortWire, RfModuleTextRepliesAreOneLinePerItemAfterMany) {
  RpcServer server;
  server.setHandler([](const Bottle& request, Bottle& reply) {
    const std::string what = request.get(0).asString();
    if (what == "many") reply = Bottle("[many] \"a b\" (x 1) 2");
    if (what == "string") reply = Bottle("\"many\" z");
    if (what == "plain") reply = Bottle("[ok] 3");
  });
  server.setTextReplies(TextReplies::rfmodule);
  server.open("/mod/rpc", local());
  auto s = dial(server.port().core());
  s->write("CONNACK /telnet\r\n");
  EXPECT_EQ(s->read_line(), "Welcome /telnet");
  s->write("d\r\nmany\r\n");
  EXPECT_EQ(s->read_line(), "\"a b\"");
  EXPECT_EQ(s->read_line(), "x 1");
  EXPECT_EQ(s->read_line(), "2");
  EXPECT_EQ(s->read_line(), "<ACK>");
  s->write("d\r\nstring\r\n");
  EXPECT_EQ(s->read_line(), "z");
  EXPECT_EQ(s->read_line(), "<ACK>");
  s->write("d\r\nnothing\r\n");
  EXPECT_EQ(s->read_line(), "<ACK>");  // no line for the empty reply
  s->write("d\r\nplain\r\n");
  EXPECT_EQ(s->read_line(), "[ok] 3");
  EXPECT_EQ(s->read_line(), "<ACK>");
  // The byte form of the [many] reply: CR LF after every line.
  EXPECT_EQ(text_reply_lines(Bottle("[many] a (b c)"), TextReplies::rfmodule), "a\r\nb c\r\n");
  EXPECT_EQ(text_reply_lines(Bottle("[many] a (b c)"), TextReplies::as_is), "[many] a (b c)\r\n");
  EXPECT_EQ(text_reply_lines(Bottle(), TextReplies::as_is), "\r\n");
}

TEST(PortWire, OurOutputSendsYarpBytes) {
  // A raw listener plays the part of a stock `yarp read /r`.
  TcpListener l("127.0.0.1", 0);
  Port out;
  out.open("/w", local());
  std::thread t([&] {
    std::string why;
    EXPECT_TRUE(out.addOutput(Contact{"/r", "127.0.0.1", l.port(), "tcp"}, Carrier::tcp, &why))
        << why;
    Bottle b = Bottle::fromString("hello world");
    EXPECT_TRUE(out.write(b));
    out.close();
  });
  auto s = l.accept();
  s->set_timeout(5000ms);
  EXPECT_EQ(to_hex(s->read_exact(15)), "59 41 E4 1E 00 00 52 50 03 00 00 00 2F 77 00");
  s->write(hex("59 41 74 27 00 00 52 50"));
  EXPECT_EQ(
      to_hex(s->read_exact(34 + 30)),
      to_hex(idx(8, 26) + hex("00 00 00 00 7E 44 00 01 04 01 00 00 02 00 00 00 05 00 00 00 68 65 "
                              "6C 6C 6F 05 00 00 00 77 6F 72 6C 64")));
  s->write(kAck);
  EXPECT_EQ(
      to_hex(s->read_exact(36)),
      "59 41 0A 00 00 00 52 50 01 01 FF FF FF FF FF FF FF FF 0A 00 00 00 00 00 00 00 02 00 00 "
      "00 7E 00 00 01 71 00");
  s->write(kAck);
  t.join();
}

TEST(PortWire, ProbeAndGarbageDoNotHurtThePort) {
  BufferedPort<Bottle> in;
  in.setStrict();
  in.open("/in", local());
  { auto probe = dial(in.core()); }  // connect and close without a byte (yarp exists)
  {
    auto g = dial(in.core());
    g->write("GET / HTTP/1.0\r\n\r\n");
  }
  {
    auto g = dial(in.core());  // valid header, then an index that lies
    g->write(hex("59 41 E4 1E 00 00 52 50 03 00 00 00 2F 77 00"));
    g->read_exact(8);
    g->write(hex("59 41 0B 00 00 00 52 50 02 01 FF FF FF FF FF FF FF FF"));
    EXPECT_FALSE(g->wait_readable());  // dropped
  }
  {
    auto g = dial(in.core());  // a declared size beyond the limit is refused before reading
    g->write(hex("59 41 E4 1E 00 00 52 50 03 00 00 00 2F 77 00"));
    g->read_exact(8);
    g->write(
        hex("59 41 0A 00 00 00 52 50 02 01 FF FF FF FF FF FF FF FF 08 00 00 00 FF FF FF 7F 00 00 "
            "00 00"));
    EXPECT_FALSE(g->wait_readable());
  }
  {
    auto g = dial(in.core());  // malformed Bottle inside a well-framed message: acked, ignored
    g->write(hex("59 41 E4 1E 00 00 52 50 03 00 00 00 2F 77 00"));
    g->read_exact(8);
    g->write(idx(8, 4) + hex("00 00 00 00 7E 44 00 01 63 00 00 00"));
    EXPECT_EQ(to_hex(g->read_exact(8)), to_hex(kAck));
    g->write(idx(8, 12) + hex("00 00 00 00 7E 44 00 01 09 01 00 00 01 00 00 00 6F 6B 00 00"));
    EXPECT_EQ(to_hex(g->read_exact(8)), to_hex(kAck));
  }
  Bottle* b = in.read();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->toString(), "[ok]");
}
