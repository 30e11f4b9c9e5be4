// Our ports answering what real YARP 3.12.3 tools send, byte for byte as a real YARP port
// (`yarp read /r`, `yarp write /w`) answered the same bytes in a capture (loopback, 2026-12-18):
// the admin commands [help] and [prop], the port commands '*' (what `yarp ping` sends), '?',
// "/NAME", "!NAME", "~NAME", and the [list] [out] exchange by which yarpmanager's
// NetworkBase::isConnected decides whether a connection exists.
#include <gtest/gtest.h>
#include <unistd.h>

#include <thread>

#include "hex.h"
#include "local_port_options.h"
#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/name_server.h"
#include "vtloc/ports/port.h"
#include "vtloc/ports/rpc.h"
#include "vtloc/ports/tcp_stream.h"

using namespace vtloc::ports;
using namespace std::chrono_literals;
using vtloc::ports::test::hex;
using vtloc::ports::test::to_hex;

namespace {

PortOptions local() { return vtloc::ports::test::local_port_options(5000ms); }

std::unique_ptr<TcpStream> dial(const PortCore& core, const std::string& header) {
  auto s = TcpStream::connect({"127.0.0.1", core.contact().port}, 2000ms);
  s->set_timeout(5000ms);
  s->write(header);
  return s;
}

// The next bytes must be exactly `expected` (the reply is read by its known length).
void expect_bytes(TcpStream& s, const std::string& expected) {
  EXPECT_EQ(s.read_exact(expected.size()), expected);
}

// Sends `request`, then the reply must be exactly `reply`.
void exchange(TcpStream& s, const std::string& request, const std::string& reply) {
  s.write(request);
  expect_bytes(s, reply);
}

// An admin connection (CONNACK admin), welcomed.
std::unique_ptr<TcpStream> admin(const PortCore& core) {
  auto a = dial(core, "CONNACK admin\r\n");
  expect_bytes(*a, "Welcome admin\r\n");
  return a;
}

std::string port_address(const PortCore& core) {
  return "tcp://127.0.0.1:" + std::to_string(core.contact().port) + "/";
}

const std::string kHelpReply =
    "[many] \"[help]                  # give this help\" \"[ver]                   # report "
    "protocol version information\" \"[add] $portname         # add an output connection\" "
    "\"[add] $portname $car    # add an output with a given protocol\" \"[del] $portname        "
    " # remove an input or output connection\" \"[list] [in]             # list input "
    "connections\" \"[list] [out]            # list output connections\" \"[list] [in]  "
    "$portname  # give details for input\" \"[list] [out] $portname  # give details for "
    "output\" \"[prop] [get]            # get all user-defined port properties\" \"[prop] [get] "
    "$prop      # get a user-defined port property (prop, val)\" \"[prop] [set] $prop $val # "
    "set a user-defined port property (prop, val)\" \"[prop] [get] $portname  # get Qos "
    "properties of a connection to/from a port\" \"[prop] [set] $portname  # set Qos properties "
    "of a connection to/from a port\" \"[prop] [get] $cur_port  # get information about current "
    "process (e.g., scheduling priority, pid)\" \"[prop] [set] $cur_port  # set properties of "
    "the current process (e.g., scheduling priority, pid)\" \"[atch] [out] $prop      # attach a "
    "portmonitor plug-in to the port's output\" \"[atch] [in]  $prop      # attach a "
    "portmonitor plug-in to the port's input\" \"[dtch] [out]            # detach portmonitor "
    "plug-in from the port's output\" \"[dtch] [in]             # detach portmonitor plug-in "
    "from the port's input\"\r\n<ACK>\r\n";

const std::string kCommandsHelp =
    "This is a YARP port.  Here are the commands it responds to:\r\n"
    "*       Gives a description of this port\r\n"
    "d       Signals the beginning of input for the port's owner\r\n"
    "do      The same as \"d\" except replies should be suppressed (\"data-only\")\r\n"
    "q       Disconnects\r\n"
    "r       Reverse connection type to be a reader\r\n"
    "/port   Requests to send output to /port\r\n"
    "!/port  Requests to stop sending output to /port\r\n"
    "~/port  Requests to stop receiving input from /port\r\n"
    "a       Signals the beginning of an administrative message\r\n"
    "?       Gives this help\r\n";

}  // namespace

TEST(PortAdminYarp, HelpIsYarpsList) {
  BufferedPort<Bottle> in;
  in.open("/r", local());
  auto a = admin(in.core());
  exchange(*a, "a\r\n[help]\r\n", kHelpReply);
}

TEST(PortAdminYarp, UserPropertiesGetAndSet) {
  BufferedPort<Bottle> in;
  in.open("/r", local());
  auto a = admin(in.core());
  exchange(*a, "a\r\n[prop] [get]\r\n", "\r\n<ACK>\r\n");
  a->write("a\r\n[prop] [get] process\r\n");  // an unknown property: nothing
  expect_bytes(*a, "\r\n<ACK>\r\n");
  exchange(*a, "a\r\n[prop] [set] color red\r\n", "[ok]\r\n<ACK>\r\n");
  exchange(*a, "a\r\n[prop] [get] color\r\n", "red\r\n<ACK>\r\n");
  exchange(*a, "a\r\n[prop] [get]\r\n", "(color red)\r\n<ACK>\r\n");
  exchange(*a, "a\r\n[prop] [get] \"/nothere\"\r\n",
           "[fail] \"cannot find any connection to/from /nothere\"\r\n<ACK>\r\n");
  exchange(*a, "a\r\n[prop]\r\n", "[fail] \"property action not known\"\r\n<ACK>\r\n");
}

// yarpmanager's and yarpviz's view of a port: asked by its own name. YARP's reply to the same
// request from `yarp read /r` was
// (sched ((policy 0) (priority 0) (tid 9108))) (process ((arguments "read /r") (name yarp)
// (pid 9099) (policy 0) (priority 0))) (platform ((hostname "127.0.0.1") (os Linux)))
// (port ((is_input 1) (is_output 0) (is_rpc 0) (type "")))
TEST(PortAdminYarp, PropGetOwnNameDescribesThreadProcessPlatformAndPort) {
  BufferedPort<Bottle> in;
  in.open("/r", local());
  RpcServer rpc;
  rpc.open("/rpc", local());
  auto a = admin(in.core());
  a->write("a\r\n[prop] [get] \"/r\"\r\n");
  const std::string line = a->read_line();
  EXPECT_EQ(a->read_line(), "<ACK>");
  // The layout YARP prints, group by group (the numbers are this process's).
  EXPECT_EQ(line.rfind("(sched ((policy ", 0), 0u) << line;
  const Bottle b = Bottle::fromString(line);
  ASSERT_EQ(b.size(), 4u) << line;
  const auto group = [&](const char* key) {
    const Bottle g = b.findGroup(key);
    return g.size() == 2 && g.get(1).asList() ? *g.get(1).asList() : Bottle();
  };
  const Bottle sched = group("sched"), process = group("process"), platform = group("platform"),
               port = group("port");
  for (const char* k : {"policy", "priority", "tid"})
    EXPECT_TRUE(sched.find(k).isInt32() || sched.find(k).isInt64()) << k << ": " << line;
  EXPECT_EQ(process.find("pid").asInt64(), ::getpid()) << line;
  EXPECT_TRUE(process.find("arguments").isString()) << line;
  EXPECT_FALSE(process.find("name").asString().empty()) << line;
  EXPECT_EQ(platform.find("hostname").asString(), "127.0.0.1") << line;
  EXPECT_EQ(platform.find("os").asString(), "Linux") << line;
  EXPECT_EQ(port.find("is_input").asInt64(), 1) << line;
  EXPECT_EQ(port.find("is_output").asInt64(), 1) << line;
  EXPECT_EQ(port.find("is_rpc").asInt64(), 0) << line;
  EXPECT_TRUE(port.find("type").isString()) << line;
  EXPECT_EQ(port.find("type").asString(), "") << line;
  auto r = admin(rpc.port().core());
  r->write("a\r\n[prop] [get] \"/rpc\"\r\n");
  EXPECT_NE(r->read_line().find("(port ((is_input 1) (is_output 0) (is_rpc 1) (type \"\")))"),
            std::string::npos);
}

// `yarp ping /r` connects as CONNACK <ping>, sends '*' and prints what comes back until
// <ACK> (against vtloc it printed nothing before: only the ack came back).
TEST(PortAdminYarp, StarDescribesThePortAsYarpPingReadsIt) {
  BufferedPort<Bottle> in;
  in.open("/r", local());
  auto w = dial(in.core(), hex("59 41 E4 1E 00 00 52 50 03 00 00 00 2F 77 00"));  // tcp from /w
  w->read_exact(8);
  for (int i = 0; i < 200 && in.core().inputCount() < 1; ++i) std::this_thread::sleep_for(5ms);
  auto p = dial(in.core(), "CONNACK <ping>\r\n");
  expect_bytes(*p, "Welcome <ping>\r\n");
  exchange(*p, "*\r\n",
           "This is /r at " + port_address(in.core()) +
               "\r\nThere are no outgoing connections\r\nThere is an input connection "
               "from /w to /r using tcp\r\nThere is an input connection from <ping> to "
               "/r using text_ack\r\n<ACK>\r\n");
}

TEST(PortAdminYarp, PortCommandsOverTextAckAndText) {
  BufferedPort<Bottle> in;
  in.open("/r", local());
  auto s = dial(in.core(), "CONNACK /probe\r\n");
  expect_bytes(*s, "Welcome /probe\r\n");
  exchange(*s, "?\r\n", kCommandsHelp + "<ACK>\r\n");
  exchange(*s, "h\r\n", kCommandsHelp + "<ACK>\r\n");
  exchange(*s, "!nothere\r\n", "Could not find an outgoing connection to nothere\r\n<ACK>\r\n");
  exchange(*s, "~nothere\r\n", "Could not find an incoming connection from nothere\r\n<ACK>\r\n");
  exchange(*s, "x\r\n",
           "Port command not understood.\r\nType d to send data to the port's owner.\r\n"
           "Type ? for help.\r\n<ACK>\r\n");
  auto t = dial(in.core(), "CONNECT /probe2\r\n");  // text: the same lines, no <ACK>
  expect_bytes(*t, "Welcome /probe2\r\n");
  exchange(*t, "?\r\n", kCommandsHelp);
}

// "/NAME", "!NAME" and "~NAME" act, with YARP's lines (a name server resolves NAME).
TEST(PortAdminYarp, SlashAddsAnOutputBangRemovesItTildeRemovesAnInput) {
  NameServerOptions ns;
  ns.port = 0;
  NameServer server(ns);
  server.start();
  PortOptions o = local();
  o.register_name = true;
  o.name_server = server.address();
  BufferedPort<Bottle> target;
  target.open("/target", o);
  BufferedPort<Bottle> in;
  in.open("/r", o);
  auto s = dial(in.core(), "CONNACK /probe\r\n");
  expect_bytes(*s, "Welcome /probe\r\n");
  exchange(*s, "/nothere\r\n", "Do not know how to connect to /nothere\r\n<ACK>\r\n");
  exchange(*s, "/target\r\n", "Added connection from /r to /target\r\n<ACK>\r\n");
  EXPECT_EQ(in.core().outputNames(), std::vector<std::string>{"/target"});
  exchange(*s, "!/target\r\n", "Removed connection from /r to /target\r\n<ACK>\r\n");
  EXPECT_TRUE(in.core().outputNames().empty());
  auto other = dial(in.core(), "CONNACK /other\r\n");
  expect_bytes(*other, "Welcome /other\r\n");
  exchange(*s, "~/other\r\n", "Removing connection from /other to /r\r\n<ACK>\r\n");
}

// The exchange yarpmanager (YarpBroker::connect / connected -> NetworkBase::isConnected) had
// with vtloc's /vtloc-simulator/cloud:o in a real `yarpmanager-console --run --connect` run:
// not yet connected, an empty reply; connected, the route with its carrier, which isConnected
// compares with the connection's <protocol>.
TEST(PortAdminYarp, ListOutIsWhatIsConnectedAsks) {
  BufferedPort<Bottle> in;
  in.open("/vtloc-localizer/cloud:i", local());
  Port out;
  out.open("/vtloc-simulator/cloud:o", local());
  auto a = admin(out.core());
  exchange(*a, "a\r\n[list] [out] \"/vtloc-localizer/cloud:i\"\r\n", "\r\n<ACK>\r\n");
  std::string why;
  ASSERT_TRUE(out.addOutput(in.core().contact(), Carrier::tcp, &why)) << why;
  exchange(*a, "a\r\n[list] [out] \"/vtloc-localizer/cloud:i\"\r\n",
           "(from \"/vtloc-simulator/cloud:o\") (to \"/vtloc-localizer/cloud:i\") (carrier "
           "tcp)\r\n<ACK>\r\n");
}

// Over tcp a port command's text is not sent (YARP writes it only on text carriers): '*' is
// acknowledged and nothing else comes back.
TEST(PortAdminYarp, StarOverTcpIsOnlyAcknowledged) {
  BufferedPort<Bottle> in;
  in.open("/r", local());
  auto s = dial(in.core(), hex("59 41 E4 1E 00 00 52 50 03 00 00 00 2F 77 00"));
  s->read_exact(8);
  s->write(
      hex("59 41 0A 00 00 00 52 50 01 01 FF FF FF FF FF FF FF FF 0A 00 00 00 00 00 00 00 02 "
          "00 00 00 7E 00 00 01 2A 00"));  // the string command "*"
  EXPECT_EQ(to_hex(s->read_exact(8)), "59 41 00 00 00 00 52 50");
}

// 'r' reverses the connection: a real `yarp write /w` acknowledged it, listed "Sending output
// from /w to /peer" and then sent its next message on the same socket as to any reader
// (captured 2026-12-24: these bytes).
TEST(PortAdminYarp, RReversesTheInputIntoAnOutput) {
  Port w;
  w.open("/w", local());
  auto s = dial(w.core(), hex("59 41 E4 1E 00 00 52 50 06 00 00 00 2F 70 65 65 72 00"));  // /peer
  s->read_exact(8);
  exchange(*s,
           hex("59 41 0A 00 00 00 52 50 01 01 FF FF FF FF FF FF FF FF 0A 00 00 00 00 00 00 00 02 "
               "00 00 00 7E 00 00 01 72 00"),  // the string command "r"
           hex("59 41 00 00 00 00 52 50"));
  for (int i = 0; i < 200 && w.core().outputNames().empty(); ++i) std::this_thread::sleep_for(5ms);
  EXPECT_EQ(w.core().outputNames(), std::vector<std::string>{"/peer"});
  std::thread writer([&] { EXPECT_TRUE(w.write(Bottle::fromString("hello world"))); });
  expect_bytes(*s, hex("59 41 0A 00 00 00 52 50 02 01 FF FF FF FF FF FF FF FF 08 00 00 00 1A 00 00 "
                       "00 00 00 00 00 00 00 00 00 7E 44 00 01 04 01 00 00 02 00 00 00 05 00 00 00 "
                       "68 65 6C 6C 6F 05 00 00 00 77 6F 72 6C 64"));
  s->write(hex("59 41 00 00 00 00 52 50"));
  writer.join();
  // An RPC server takes no outputs: the connection stays an input (acknowledged as a command).
  RpcServer rpc;
  rpc.open("/rpc", local());
  auto r = dial(rpc.port().core(), hex("59 41 E4 1E 00 00 52 50 06 00 00 00 2F 70 65 65 72 00"));
  r->read_exact(8);
  exchange(*r,
           hex("59 41 0A 00 00 00 52 50 01 01 FF FF FF FF FF FF FF FF 0A 00 00 00 00 00 00 00 02 "
               "00 00 00 7E 00 00 01 72 00"),
           hex("59 41 00 00 00 00 52 50"));
  EXPECT_TRUE(rpc.port().core().outputNames().empty());
}

// Over plain text (CONNECT, no acks) a real YARP RPC server (`yarp rpcserver /s`) still writes
// the reply to 'd' and to an admin message, without <ACK>; 'D' gets nothing (captured). vtloc's
// ports wrote nothing on text.
TEST(PortAdminYarp, TextCarrierCarriesRepliesWithoutAcks) {
  RpcServer server;
  server.setHandler([](const Bottle& request, Bottle& reply) { reply = request; });
  server.open("/s", local());
  auto s = dial(server.port().core(), "CONNECT /t\r\n");
  expect_bytes(*s, "Welcome /t\r\n");
  exchange(*s, "d\r\nhello there\r\n", "hello there\r\n");
  s->write("D\r\nno reply\r\n");
  exchange(*s, "a\r\n[ver]\r\n", "[ver] 1 2 3\r\n");  // the first bytes after the 'D'
}
