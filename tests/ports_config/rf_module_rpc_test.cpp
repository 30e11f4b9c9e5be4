// RFModule::attach on a real RpcServer over loopback (no name server): a client's `quit`
// gets YARP's [bye] and ends a running module; other commands reach respond().
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "vtloc/ports/rf_module.h"
#include "vtloc/ports/rpc.h"

namespace vp = vtloc::ports;

namespace {

vp::PortOptions loopback() {
  vp::PortOptions o;
  o.register_name = false;  // no name server in unit tests
  return o;
}

class Echoing : public vp::RFModule {
 public:
  std::atomic<int> updates{0};
  std::atomic<int> closes{0};
  double getPeriod() override { return 3600.0; }  // only a stop can end the sleep
  bool updateModule() override {
    ++updates;
    return true;
  }
  bool respond(const vp::Bottle& command, vp::Bottle& reply) override {
    if (command.get(0).asString() != "echo") return false;  // fall back to basicRespond
    reply = command.tail();
    return true;
  }
  bool close() override {
    ++closes;
    return true;
  }
};

}  // namespace

TEST(RFModuleRpc, QuitOverRpcStopsTheRunningModule) {
  Echoing module;
  vp::RpcServer server;
  module.attach(server);
  server.open("/cfgtest/rpc", loopback());
  vp::RpcClient client;
  client.open("/cfgtest/client", loopback());
  ASSERT_TRUE(client.connect(server.port().core().contact()));

  std::atomic<int> rc{-1};
  std::thread runner([&] {
    vp::ResourceFinder rf;
    rc = module.runModule(rf);
  });
  while (module.updates.load() == 0) std::this_thread::yield();

  vp::Bottle reply;
  ASSERT_TRUE(client.write(vp::Bottle::fromString("echo 1 (2 3) four"), reply));
  EXPECT_EQ(reply.toString(), "1 (2 3) four");
  reply.clear();
  ASSERT_TRUE(client.write(vp::Bottle::fromString("what"), reply));
  EXPECT_EQ(reply.toString(), "\"command not recognized\"");
  EXPECT_FALSE(module.isStopping());
  reply.clear();
  ASSERT_TRUE(client.write(vp::Bottle::fromString("quit"), reply));
  EXPECT_EQ(reply.toString(), "[bye]");
  runner.join();  // would hang for an hour if quit did not wake the loop
  EXPECT_EQ(rc.load(), 0);
  EXPECT_EQ(module.updates.load(), 1);
  EXPECT_EQ(module.closes.load(), 1);
  client.close();
  server.close();
}

namespace {

// Closes its own RPC server in close(), as real modules do, and answers `quit` slowly: the loop
// ends and close() runs while the reply is still to be written.
class ClosesItsServer : public vp::RFModule {
 public:
  vp::RpcServer server;
  std::atomic<int> updates{0};
  double getPeriod() override { return 3600.0; }
  bool updateModule() override {
    ++updates;
    return true;
  }
  bool respond(const vp::Bottle& command, vp::Bottle& reply) override {
    if (command.get(0).asString() != "quit") return false;
    stopModule(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    reply.addVocab32("bye");
    return true;
  }
  bool close() override {
    server.close();
    return true;
  }
};

}  // namespace

TEST(RFModuleRpc, CloseWaitsForTheReplyOfTheRequestThatStoppedTheModule) {
  ClosesItsServer module;
  module.attach(module.server);
  module.server.open("/cfgtest/rpc2", loopback());
  vp::RpcClient client;
  client.open("/cfgtest/client2", loopback());
  ASSERT_TRUE(client.connect(module.server.port().core().contact()));
  std::atomic<int> rc{-1};
  std::thread runner([&] {
    vp::ResourceFinder rf;
    rc = module.runModule(rf);
  });
  while (module.updates.load() == 0) std::this_thread::yield();
  vp::Bottle reply;
  std::string why;
  EXPECT_TRUE(client.write(vp::Bottle::fromString("quit"), reply, &why)) << why;
  EXPECT_EQ(reply.toString(), "[bye]");
  runner.join();
  EXPECT_EQ(rc.load(), 0);
  client.close();
}
