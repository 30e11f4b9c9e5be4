// RPC timeouts and hostile input across processes: nothing crashes or hangs a port.
#include <gtest/gtest.h>

#include <atomic>

#include "fixture.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/rpc.h"
#include "vtloc/ports/tcp_stream.h"

using namespace vtloc::ports;
using namespace std::chrono_literals;
using vtloc::test::YarpEnv;

TEST_F(YarpEnv, RpcThroughToolsAndTimeouts) {
  auto echo = start({"vtloc", "rpcserver", "/echo", "--echo"});
  ASSERT_TRUE(wait_registered("/echo"));
  auto rpc = start({"vtloc", "rpc", "/echo"});
  rpc->write("\"hello\" 1\n(nested (list 2.5))\n");
  EXPECT_EQ(rpc->read_line(), "hello 1");
  EXPECT_EQ(rpc->read_line(), "(nested (list 2.5))");
  rpc->close_stdin();
  EXPECT_EQ(rpc->wait(), 0);

  std::atomic<bool> stuck{true};
  RpcServer slow;
  slow.setHandler([&](const Bottle& req, Bottle& reply) {
    if (req.get(0).asString() == "hang")
      while (stuck) std::this_thread::sleep_for(5ms);
    reply.addString("done");
    reply.append(req);
  });
  slow.open("/slow", port_options());
  auto client = start({"vtloc", "rpc", "/slow", "--timeout", "0.3"});
  client->write("hang\nafter\n");
  // The hung request times out; the client reconnects and the next one is answered.
  EXPECT_EQ(client->read_line(), "done after");
  client->close_stdin();
  EXPECT_EQ(client->wait(), 1);  // one request failed
  stuck = false;
  echo->signal(SIGINT);
  EXPECT_EQ(echo->wait(), 0);
}

TEST_F(YarpEnv, OversizeAndMalformedMessagesAreRejected) {
  PortOptions o = port_options();
  o.max_message_bytes = 2000;
  BufferedPort<Bottle> in;
  in.setStrict();
  in.open("/in", o);
  {
    auto w = start({"vtloc", "write", "/big", "/in"});
    w->write("small first\n" + std::string(5000, 'x') + "\n");
    w->close_stdin();
    EXPECT_EQ(w->wait(), 0);  // the writer survives its connection being dropped
  }
  // Garbage from raw sockets: unknown carrier, lying index, truncated header.
  for (const std::string& junk :
       {std::string("GET / HTTP/1.1\r\n\r\n"),
        std::string("YA\xE4\x1E\0\0RP\x03\0\0\0/g\0YA\x0B\0\0\0RPxxxxxxxxxx", 33),
        std::string("YA\xE4\x1E", 4)}) {
    auto s = TcpStream::connect({"127.0.0.1", in.core().contact().port}, 2000ms);
    s->write(junk);
  }
  {
    auto w = start({"vtloc", "write", "/ok", "/in"});
    w->write("still served\n");
    w->close_stdin();
    EXPECT_EQ(w->wait(), 0);
  }
  Bottle* b = in.read();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->toString(), "small first");
  b = in.read();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->toString(), "still served");
  EXPECT_EQ(in.read(false), nullptr);  // the oversize message never arrived
}

TEST_F(YarpEnv, ToolsFailCleanlyOnBadInput) {
  auto noname = start({"vtloc", "read", "bad name"});
  EXPECT_EQ(noname->wait(), 2);
  auto unknown = start({"vtloc", "frobnicate"});
  EXPECT_EQ(unknown->wait(), 2);
  auto q = start({"vtloc", "name", "query", "/nothere"});
  EXPECT_EQ(q->wait(), 1);
  auto q2 = start({"vtloc", "name", "query", "/root", "--json"});
  auto j = nlohmann::json::parse(q2->read_line());
  EXPECT_EQ(j["port"].get<int>(), addr_.port);
  EXPECT_EQ(q2->wait(), 0);
  auto help = start({"vtloc-server", "--help"});
  EXPECT_NE(help->read_line().find("Usage: vtloc-server"), std::string::npos);
  EXPECT_EQ(help->wait(), 0);
  auto badopt = start({"vtloc-server", "--bogus"});
  EXPECT_EQ(badopt->wait(), 2);
}
