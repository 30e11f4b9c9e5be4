// Name server and name client against the reference exchanges (§1.3, §8 A/B/E), and the
// connect/disconnect admin flow of `yarp connect` through the name server.
#include "vtloc/ports/name_server.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/port.h"
#include "vtloc/ports/tcp_stream.h"

using namespace vtloc::ports;
using namespace std::chrono_literals;

namespace {

class NameServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    NameServerOptions o;
    o.port = 0;
    server_ = std::make_unique<NameServer>(o);
    server_->start();
    addr_ = server_->address();
  }
  std::unique_ptr<TcpStream> dial() {
    auto s = TcpStream::connect({addr_.host, addr_.port}, 2000ms);
    s->set_timeout(5000ms);
    return s;
  }
  PortOptions port_options() {
    PortOptions p;
    p.name_server = addr_;
    return p;
  }
  std::unique_ptr<NameServer> server_;
  NameServerAddress addr_;
};

}  // namespace

TEST_F(NameServerTest, RegisterQueryUnregisterGoldenLines) {
  auto s = dial();
  s->write("NAME_SERVER register /foo tcp 127.0.0.1 12345\r\n");
  EXPECT_EQ(s->read_line(), "registration name /foo ip 127.0.0.1 port 12345 type tcp");
  EXPECT_EQ(s->read_line(), "*** end of message");
  // Same connection, next line: the server skips 12 bytes of prefix again.
  s->write("NAME_SERVER query /foo\n");
  EXPECT_EQ(s->read_line(), "registration name /foo ip 127.0.0.1 port 12345 type tcp");
  EXPECT_EQ(s->read_line(), "*** end of message");
  s->write("NAME_SERVER unregister /foo\n");
  EXPECT_EQ(s->read_exact(20), "*** end of message\r\n");
  s->write("NAME_SERVER query /nothere\n");
  EXPECT_EQ(s->read_exact(20), "*** end of message\r\n");
  s->write("NAME_SERVER announce /r\n");
  EXPECT_EQ(s->read_exact(6), "[ok]\r\n");
}

TEST_F(NameServerTest, AllocationPropertiesAndList) {
  NameClient nc(addr_);
  Contact bar = nc.registerName(Contact{"/bar", "", 0, "tcp"});
  EXPECT_EQ(bar.port, addr_.port + 2);
  EXPECT_EQ(bar.host, "127.0.0.1");  // the peer's address as the server sees it
  EXPECT_EQ(nc.command("set /bar color red green", true),
            std::vector<std::string>{"port /bar property color = green red"});
  EXPECT_EQ(nc.command("get /bar color"),
            std::vector<std::string>{"port /bar property color = green red"});
  EXPECT_EQ(nc.command("check /bar color red"),
            std::vector<std::string>{"port /bar property color value red present true"});
  nc.registerName(Contact{"/alpha", "127.0.0.1", 4000, "tcp"});
  auto all = nc.list();
  ASSERT_EQ(all.size(), 3u);  // /alpha, /bar, /root (alphabetical)
  EXPECT_EQ(all[0].name, "/alpha");
  EXPECT_EQ(all[2].name, "/root");
  EXPECT_EQ(all[2].port, addr_.port);
  nc.unregisterName("/bar");
  EXPECT_FALSE(nc.query("/bar").has_value());
  // "..." fields: what a port sends when only its socket number is fixed.
  EXPECT_EQ(nc.command("register /r ... ... 10100", true),
            std::vector<std::string>{"registration name /r ip 127.0.0.1 port 10100 type tcp"});
}

TEST_F(NameServerTest, PortsRegisterAndConnectLikeYarpConnect) {
  Port out;
  out.open("/out", port_options());
  BufferedPort<Bottle> in;
  in.setStrict();
  in.open("/r", port_options());
  NameClient nc(addr_);
  auto q = nc.query("/out");
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(q->port, out.core().contact().port);

  // The admin exchange of §8 E, byte for byte.
  auto a = TcpStream::connect({q->host, q->port}, 2000ms);
  a->set_timeout(5000ms);
  a->write("CONNACK admin\r\n");
  EXPECT_EQ(a->read_line(), "Welcome admin");
  a->write("a\r\n[list] [out] \"/r\"\r\n");
  EXPECT_EQ(a->read_exact(9), "\r\n<ACK>\r\n");  // empty line: no such output yet
  a->write("a\r\n[add] \"tcp://r\"\r\n");
  EXPECT_EQ(a->read_line(), "0 \"Added connection from /out to tcp://r\\r\\n\"");
  EXPECT_EQ(a->read_line(), "<ACK>");
  a->write("a\r\n[list] [out] \"/r\"\r\n");
  EXPECT_EQ(a->read_line(), "(from \"/out\") (to \"/r\") (carrier tcp)");
  EXPECT_EQ(a->read_line(), "<ACK>");

  ASSERT_TRUE(out.write(Bottle::fromString("hello world")));
  Bottle* b = in.read();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->toString(), "hello world");
  EXPECT_EQ(connection_carrier(nc, "/out", "/r"), std::optional<std::string>("tcp"));

  a->write("a\r\n[del] \"/r\"\r\n");
  EXPECT_EQ(a->read_line(), "0 \"Removed connection from /out to /r\\r\\n\"");
  EXPECT_EQ(a->read_line(), "<ACK>");
  a->write("a\r\n[del] \"/r\"\r\n");
  EXPECT_EQ(a->read_line(),
            "-1 \"Could not find an outgoing connection to /r\\r\\nCould not find an incoming "
            "connection from /r\\r\\n\"");
  EXPECT_EQ(out.core().outputCount(), 0u);

  // The same through the admin client, with an explicit carrier.
  AdminResult r = connect_ports(nc, "/out", "/r", "text_ack");
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(connection_carrier(nc, "/out", "/r"), std::optional<std::string>("text_ack"));
  ASSERT_TRUE(out.write(Bottle::fromString("via text")));
  b = in.read();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->toString(), "via text");
  EXPECT_TRUE(disconnect_ports(nc, "/out", "/r").ok);
  EXPECT_FALSE(disconnect_ports(nc, "/out", "/r").ok);
  EXPECT_FALSE(connect_ports(nc, "/out", "/nothere").ok);
}

TEST_F(NameServerTest, CloseUnregistersAndNameCanBeReused) {
  NameClient nc(addr_);
  {
    BufferedPort<Bottle> r;
    r.open("/again", port_options());
    EXPECT_TRUE(nc.query("/again").has_value());
  }
  EXPECT_FALSE(nc.query("/again").has_value());
  BufferedPort<Bottle> r2;
  r2.open("/again", port_options());
  EXPECT_TRUE(nc.query("/again").has_value());
}

TEST(NameConfig, FilesAndNamespaces) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("vtloc-nc-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ::setenv("YARP_CONFIG_HOME", dir.c_str(), 1);
  ::unsetenv("YARP_NAMESPACE");
  EXPECT_EQ(yarp_config_home(), dir);
  EXPECT_EQ(yarp_namespace(), "/root");
  EXPECT_EQ(name_server_file(), dir / "yarp.conf");
  EXPECT_THROW(find_name_server(), std::runtime_error);
  write_name_server_file(name_server_file(), {"127.0.0.1", 10000, "yarp"});
  std::ifstream in(dir / "yarp.conf");
  std::string content((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(content, "127.0.0.1 10000 yarp\n");
  EXPECT_EQ(find_name_server().port, 10000);
  ::setenv("YARP_NAMESPACE", "/my/ns", 1);
  EXPECT_EQ(yarp_namespace(), "/my/ns");
  EXPECT_EQ(name_server_file_name("/my/ns"), "_my_ns.conf");
  ::unsetenv("YARP_NAMESPACE");
  EXPECT_EQ(parse_name_server_config("[name]\nhost 10.0.0.2\nport 10005\n", "x").port, 10005);
  EXPECT_THROW(parse_name_server_config("garbage", "file.conf"), std::runtime_error);
  EXPECT_TRUE(is_valid_port_name("/a/b:o"));
  EXPECT_FALSE(is_valid_port_name("a"));
  EXPECT_FALSE(is_valid_port_name("/a/"));
  EXPECT_FALSE(is_valid_port_name("/a b"));
  fs::remove_all(dir);
  ::unsetenv("YARP_CONFIG_HOME");
}

// ---- yarpserver's replies beyond the basics (serversql NameServiceOnTriples / Subscriber) ----

namespace {

// The lines a raw NAME_SER client reads for one request, up to and including the end line.
std::vector<std::string> raw_lines(TcpStream& s, const std::string& request) {
  s.write("NAME_SERVER " + request + "\n");
  std::vector<std::string> lines;
  for (;;) {
    std::string l = s.read_line();
    lines.push_back(l);
    if (l.size() > 1 && (l[0] == '*' || l[0] == '[')) return lines;
  }
}

}  // namespace

TEST_F(NameServerTest, BotListIsWhatYarpCleanParses) {
  NameClient nc(addr_);
  nc.registerName(Contact{"/a", "127.0.0.1", 4001, "tcp"});
  Bottle r = server_->apply(Bottle("bot list"), "127.0.0.1");
  EXPECT_EQ(r.toString(),
            "ports (port (name \"/a\") (ip \"127.0.0.1\") (port_number 4001) "
            "(carrier tcp)) (port (name \"/root\") (ip \"127.0.0.1\") (port_number " +
                std::to_string(addr_.port) + ") (carrier tcp))");
  // What yarp clean reads of each entry: the name under the key "name".
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.get(1).asList()->find("name").asString(), "/a");
  // The same through the NAME_SERVER prefix and over a line connection (one Bottle line).
  EXPECT_EQ(server_->apply(Bottle("NAME_SERVER bot list"), "127.0.0.1"), r);
  auto s = dial();
  EXPECT_EQ(raw_lines(*s, "gc"),
            (std::vector<std::string>{"garbage collection done.", "*** end of message"}));
}

// Real `yarp clean --timeout 0.5` (YARP 3.12.3) against yarpserver and against vtloc-server,
// captured: over an admin text_ack connection it sends `bot list`, probes each port, sends
// NAME_SERVER unregister for each one that does not answer, then `gc` over a second admin
// connection and prints the reply's text. yarpserver's line replies ("old") travel over such a
// connection as raw lines and the terminator, then <ACK> (NameServerConnectionHandler's
// appendText); vtloc-server sent a Bottle of quoted strings, so `yarp clean` printed
// "Name server says: \"garbage collection done.\"" and `list` came back as one quoted line.
TEST_F(NameServerTest, YarpCleanExchangeOverAdminConnections) {
  TcpListener live("127.0.0.1", 0);
  int dead_port = 0;
  {
    TcpListener gone("127.0.0.1", 0);
    dead_port = gone.port();
  }
  NameClient nc(addr_);
  nc.registerName(Contact{"/live", "127.0.0.1", live.port(), "tcp"});
  nc.registerName(Contact{"/stale", "127.0.0.1", dead_port, "tcp"});
  auto a = dial();
  a->write("CONNACK admin\r\n");
  EXPECT_EQ(a->read_exact(15), "Welcome admin\r\n");
  a->write("d\r\nbot list\r\n");
  const std::string listing = "ports (port (name \"/live\") (ip \"127.0.0.1\") (port_number " +
                              std::to_string(live.port()) +
                              ") (carrier tcp)) (port (name \"/root\") (ip \"127.0.0.1\") "
                              "(port_number " +
                              std::to_string(addr_.port) +
                              ") (carrier tcp)) (port (name \"/stale\") (ip \"127.0.0.1\") "
                              "(port_number " +
                              std::to_string(dead_port) + ") (carrier tcp))\r\n<ACK>\r\n";
  EXPECT_EQ(a->read_exact(listing.size()), listing);
  a->write("d\r\nquery /live\r\n");
  const std::string query = "registration name /live ip 127.0.0.1 port " +
                            std::to_string(live.port()) +
                            " type tcp\r\n*** end of message\r\n<ACK>\r\n";
  EXPECT_EQ(a->read_exact(query.size()), query);
  a->write("d\r\nquery /nothere\r\n");
  EXPECT_EQ(a->read_exact(27), "*** end of message\r\n<ACK>\r\n");
  auto u = dial();
  u->write("NAME_SERVER unregister /stale\n");
  EXPECT_EQ(u->read_exact(20), "*** end of message\r\n");
  auto g = dial();
  g->write("CONNACK admin\r\n");
  EXPECT_EQ(g->read_exact(15), "Welcome admin\r\n");
  g->write("d\r\ngc\r\n");
  EXPECT_EQ(g->read_exact(53), "garbage collection done.\r\n*** end of message\r\n<ACK>\r\n");
  EXPECT_FALSE(nc.query("/stale"));
  EXPECT_TRUE(nc.query("/live"));
  // yarpserver answers over plain text (CONNECT) too, without <ACK>.
  auto t = dial();
  t->write("CONNECT anon\r\n");
  EXPECT_EQ(t->read_exact(14), "Welcome anon\r\n");
  t->write("d\r\ngc\r\n");
  EXPECT_EQ(t->read_exact(46), "garbage collection done.\r\n*** end of message\r\n");
}

TEST_F(NameServerTest, ListFiltersByPrefixAsYarpserver) {
  NameClient nc(addr_);
  for (const char* n : {"/a", "/a/x", "/a/y", "/ab", "/b"})
    nc.registerName(Contact{n, "127.0.0.1", 4000, "tcp"});
  auto names = [&](const std::string& cmd) {
    std::vector<std::string> out;
    for (const std::string& l : nc.command(cmd))
      if (auto c = Contact::fromRegistration(l)) out.push_back(c->name);
    return out;
  };
  EXPECT_EQ(names("list /a"), (std::vector<std::string>{"/a", "/a/x", "/a/y"}));  // not /ab
  EXPECT_EQ(names("list /a/"), (std::vector<std::string>{"/a/x", "/a/y"}));
  EXPECT_EQ(names("list /ab"), (std::vector<std::string>{"/ab"}));
  EXPECT_EQ(names("list /zzz"), std::vector<std::string>{});
  EXPECT_EQ(names("list").size(), 6u);  // and /root
}

TEST_F(NameServerTest, UnknownPortsGetYarpserversReplies) {
  auto s = dial();
  const std::vector<std::string> end_only{"*** end of message"};
  EXPECT_EQ(raw_lines(*s, "get /nothere color"), end_only);
  EXPECT_EQ(raw_lines(*s, "check /nothere color red"), end_only);
  EXPECT_EQ(raw_lines(*s, "set /nothere color red"), end_only);
  EXPECT_EQ(raw_lines(*s, "frobnicate /x"), end_only);
  EXPECT_EQ(server_->apply(Bottle("bot query /nothere"), "127.0.0.1").toString(),
            "port (error -2 \"port not known\")");
  EXPECT_EQ(raw_lines(*s, "route /a /b"),
            (std::vector<std::string>{"port /a route /b = tcp://b", "*** end of message"}));
  const auto help = raw_lines(*s, "help");
  ASSERT_GE(help.size(), 3u);
  EXPECT_EQ(help[0], "Here are some ways to use the name server:");
  EXPECT_EQ(help[1], "+ help");
  EXPECT_EQ(help.back(), "*** end of message");
  // Bottle mode of get: the values themselves.
  NameClient nc(addr_);
  nc.registerName(Contact{"/p", "127.0.0.1", 4000, "tcp"});
  nc.command("set /p process 1234", true);
  EXPECT_EQ(server_->apply(Bottle("bot get /p process"), "127.0.0.1").toString(), "1234");
}

TEST_F(NameServerTest, AnonymousNamesAreTmpPortN) {
  NameClient nc(addr_);
  auto reg = [&](const std::string& what) {
    auto lines = nc.command("register " + what, true);
    EXPECT_EQ(lines.size(), 1u);
    auto c = Contact::fromRegistration(lines.at(0));
    return c ? c->name : std::string("?");
  };
  EXPECT_EQ(reg("..."), "/tmp/port/1");
  EXPECT_EQ(reg("..."), "/tmp/port/2");
  EXPECT_EQ(reg("=/rpc"), "/tmp/port/3=/rpc");  // yarpserver appends the name as given
  nc.unregisterName("/tmp/port/1");
  EXPECT_EQ(reg("..."), "/tmp/port/1");  // a freed anonymous name is used again first
  EXPECT_EQ(reg("..."), "/tmp/port/4");
}

TEST_F(NameServerTest, SocketNumbersAreMonotonicAndStickyPerName) {
  NameClient nc(addr_);
  auto port_of = [&](const std::string& name) {
    return nc.registerName(Contact{name, "", 0, "tcp"}).port;
  };
  const int base = addr_.port;
  EXPECT_EQ(port_of("/a"), base + 2);
  EXPECT_EQ(port_of("/b"), base + 3);
  nc.unregisterName("/a");
  EXPECT_EQ(port_of("/c"), base + 4);  // not the freed base + 2
  EXPECT_EQ(port_of("/a"), base + 2);  // its own number again
  nc.unregisterName("/b");
  EXPECT_EQ(port_of("/b"), base + 3);
  EXPECT_EQ(port_of("/b"), base + 3);  // re-registering a live name keeps it too
}

TEST_F(NameServerTest, PersistentConnectionIsRestoredWhenAPortComesBack) {
  Port out;
  out.open("/persist/out", port_options());
  NameClient nc(addr_);
  {
    BufferedPort<Bottle> in;
    in.open("/persist/in", port_options());
    Bottle r = server_->apply(Bottle("subscribe /persist/out /persist/in"), "127.0.0.1");
    EXPECT_EQ(r.toString(), "[ok]");
    bool connected = false;
    for (int i = 0; i < 200 && !connected; ++i) {
      connected = connection_carrier(nc, "/persist/out", "/persist/in").has_value();
      if (!connected) std::this_thread::sleep_for(10ms);
    }
    EXPECT_TRUE(connected) << "subscribing two live ports connects them";
  }
  // The input closed (and unregistered); the output notices its peer is gone. The wish stays and
  // is listed.
  bool dropped = false;
  for (int i = 0; i < 300 && !dropped; ++i) {
    dropped = !connection_carrier(nc, "/persist/out", "/persist/in").has_value();
    if (!dropped) {
      (void)out.write(Bottle("probe"));  // a write to the closed input makes the output see it
      std::this_thread::sleep_for(10ms);
    }
  }
  ASSERT_TRUE(dropped);
  EXPECT_EQ(server_->apply(Bottle("subscribe"), "127.0.0.1").toString(),
            "subscriptions (subscription (src \"/persist/out\") (dest \"/persist/in\"))");
  BufferedPort<Bottle> again;
  again.setStrict();
  again.open("/persist/in", port_options());
  bool restored = false;
  for (int i = 0; i < 300 && !restored; ++i) {
    restored = connection_carrier(nc, "/persist/out", "/persist/in").has_value();
    if (!restored) std::this_thread::sleep_for(10ms);
  }
  ASSERT_TRUE(restored) << "the announce of the new /persist/in restores the connection";
  ASSERT_TRUE(out.write(Bottle("after restart")));
  Bottle* b = again.read();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->toString(), "after restart");
  EXPECT_EQ(server_->apply(Bottle("unsubscribe /persist/out /persist/in"), "127.0.0.1").toString(),
            "[ok]");
  EXPECT_EQ(server_->apply(Bottle("subscribe"), "127.0.0.1").toString(), "subscriptions");
}

// YARP 3.12.3's NetworkClock subscribes with carrier-qualified names as Contact::toString writes
// them ("tcp:/" + "/port"); yarpdatadumper with YARP_CLOCK sent exactly this text line
// (captured against vtloc-server, 2026-12-24) and then waited for a clock that never came.
TEST_F(NameServerTest, SubscribeWithYarpsCarrierQualifiedNamesConnects) {
  NameClient nc(addr_);
  Port out;
  out.open("/sim/clock:o", port_options());
  BufferedPort<Bottle> in;
  in.open("/vm/dumper/42/clock:i", port_options());
  auto s = dial();
  s->write("NAME_SERVER subscribe tcp://sim/clock:o tcp://vm/dumper/42/clock:i\n");
  s->read_line();
  bool connected = false;
  for (int i = 0; i < 300 && !connected; ++i) {
    connected = connection_carrier(nc, "/sim/clock:o", "/vm/dumper/42/clock:i").has_value();
    if (!connected) std::this_thread::sleep_for(10ms);
  }
  EXPECT_TRUE(connected);
}

TEST_F(NameServerTest, PersistToExpiresWhenItsInputCloses) {
  NameClient nc(addr_);
  Port out;
  out.open("/pt/out", port_options());
  {
    BufferedPort<Bottle> in;
    in.open("/pt/in", port_options());
    EXPECT_EQ(server_->apply(Bottle("subscribe /pt/out /pt/in to"), "127.0.0.1").toString(),
              "[ok]");
    EXPECT_EQ(server_->apply(Bottle("subscribe /pt/out"), "127.0.0.1").toString(),
              "subscriptions (subscription (src \"/pt/out\") (dest \"/pt/in\") (mode to))");
  }
  EXPECT_EQ(server_->apply(Bottle("subscribe /pt/out"), "127.0.0.1").toString(), "subscriptions");
}

// One error style for one kind of failure (errors.h): an unreachable peer or name server is an
// answer of the admin client (false + why, or nullopt), never an exception.
TEST_F(NameServerTest, UnreachablePeersAreAnswersNotExceptions) {
  NameClient nc(addr_);
  nc.registerName(Contact{"/ghost", "127.0.0.1", 1, "tcp"});  // nothing listens on port 1
  nc.registerName(Contact{"/sink", "127.0.0.1", 1, "tcp"});
  std::optional<std::string> carrier = std::string("unset");
  EXPECT_NO_THROW(carrier = connection_carrier(nc, "/ghost", "/sink"));
  EXPECT_FALSE(carrier.has_value()) << *carrier;
  const AdminResult r = connect_ports(nc, "/ghost", "/sink");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message.rfind("cannot reach /ghost: ", 0), 0u) << r.message;

  const NameClient no_server(NameServerAddress{"127.0.0.1", 1});
  carrier = std::string("unset");
  EXPECT_NO_THROW(carrier = connection_carrier(no_server, "/ghost", "/sink"));
  EXPECT_FALSE(carrier.has_value()) << *carrier;
  EXPECT_FALSE(connect_ports(no_server, "/ghost", "/sink").ok);
}

// A live port's name is not taken over silently: a second port opening it is refused with the
// holder's address; the holder keeps its registration; once it is gone (or unregistered) the
// name is free again.
TEST_F(NameServerTest, LiveNameIsNotTakenOver) {
  NameClient nc(addr_);
  BufferedPort<Bottle> holder;
  holder.open("/owner", port_options());
  const Contact held = *nc.query("/owner");
  BufferedPort<Bottle> impostor;
  try {
    impostor.open("/owner", port_options());
    FAIL() << "the second open succeeded";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("a live port holds it at " + held.host + ":" + std::to_string(held.port)),
              std::string::npos)
        << what;
  }
  EXPECT_EQ(nc.query("/owner")->port, held.port) << "the registration went to the impostor";
  // Over the line protocol, as a YARP client sends it: no registration line, the reason.
  auto s = dial();
  s->write("NAME_SERVER register /owner tcp 127.0.0.1 1\r\n");
  EXPECT_EQ(s->read_line().rfind("*** registration of /owner refused", 0), 0u);
  // The same address again is the holder re-registering itself: accepted.
  EXPECT_EQ(nc.registerName(held).port, held.port);
  // A dead holder's name is free (its process died without unregistering).
  int gone_port = 0;
  {
    TcpListener gone("127.0.0.1", 0);
    gone_port = gone.port();
  }
  nc.registerName({"/ghost", "127.0.0.1", gone_port, "tcp"});
  BufferedPort<Bottle> heir;
  heir.open("/ghost", port_options());
  EXPECT_NE(nc.query("/ghost")->port, gone_port);
  // Explicitly unregistered first: the replacement is what was asked for.
  nc.unregisterName("/owner");
  BufferedPort<Bottle> replacement;
  replacement.open("/owner", port_options());
  EXPECT_NE(nc.query("/owner")->port, held.port);
}

// Found by fuzz_handshake: commands reaching a server that is not started (or already stopped)
// get the empty reply; gc and register used to dereference the missing registry.
TEST(NameServerNotStarted, CommandsGetTheEmptyReply) {
  NameServer idle(NameServerOptions{});
  for (const char* command : {"gc", "bot gc", "register /x", "query /x", "list", "announce /x"}) {
    const Bottle reply = idle.apply(Bottle::fromString(command), "127.0.0.1");
    EXPECT_EQ(reply.get(0).toString(), "old") << command << " -> " << reply.toString();
  }
}
