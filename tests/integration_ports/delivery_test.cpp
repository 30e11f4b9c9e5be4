// Name server + writer + reader processes: lossless Port delivery, strict and latest-wins
// BufferedPort readers, CLI connect/disconnect, and a reader killed mid-stream.
#include <gtest/gtest.h>

#include "fixture.h"
#include "vtloc/ports/admin_client.h"
#include "vtloc/ports/buffered_port.h"

using namespace vtloc::ports;
using vtloc::test::YarpEnv;

namespace {
std::string line(int i) {
  return "sample " + std::to_string(i) + " (x " + std::to_string(i * 0.5) + ")";
}
std::string printed(int i) { return Bottle::fromString(line(i)).toString(); }
}  // namespace

TEST_F(YarpEnv, WriterToReaderProcessIsLossless) {
  auto reader = start({"vtloc", "read", "/r", "--count", "300"});
  ASSERT_TRUE(wait_registered("/r"));
  auto writer = start({"vtloc", "write", "/w", "/r"});
  std::string all;
  for (int i = 0; i < 300; ++i) all += line(i) + "\n";
  writer->write(all);
  writer->close_stdin();
  for (int i = 0; i < 300; ++i) ASSERT_EQ(reader->read_line(), printed(i)) << "message " << i;
  EXPECT_EQ(writer->wait(), 0);
  EXPECT_EQ(reader->wait(), 0);
  EXPECT_TRUE(wait_unregistered("/r"));
  EXPECT_TRUE(wait_unregistered("/w"));
}

TEST_F(YarpEnv, StrictAndLatestWinsReaders) {
  BufferedPort<Bottle> strict, latest;
  strict.setStrict();
  strict.open("/strict", port_options());
  latest.open("/latest", port_options());
  auto writer = start({"vtloc", "write", "/w", "/strict", "/latest"});
  std::string all;
  for (int i = 0; i < 100; ++i) all += line(i) + "\n";
  writer->write(all);
  writer->close_stdin();
  ASSERT_EQ(writer->wait(), 0);  // every write was acked by both readers
  for (int i = 0; i < 100; ++i) {
    Bottle* b = strict.read(false);
    ASSERT_NE(b, nullptr) << "strict reader lost message " << i;
    EXPECT_EQ(b->toString(), printed(i));
  }
  Bottle* b = latest.read(false);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->toString(), printed(99));
  EXPECT_EQ(latest.read(false), nullptr);
}

TEST_F(YarpEnv, CliConnectDisconnectAndCarriers) {
  auto reader = start({"vtloc", "read", "/r"});
  ASSERT_TRUE(wait_registered("/r"));
  auto writer = start({"vtloc", "write", "/w"});
  ASSERT_TRUE(wait_registered("/w"));
  for (const char* carrier : {"tcp", "fast_tcp", "text", "text_ack"}) {
    auto c = start({"vtloc", "connect", "/w", "/r", carrier});
    EXPECT_EQ(c->read_line(), std::string("Added connection from /w to ") + carrier + "://r");
    ASSERT_EQ(c->wait(), 0);
    writer->write(std::string("via ") + carrier + "\n");
    EXPECT_EQ(reader->read_line(), std::string("via ") + carrier);
    auto d = start({"vtloc", "disconnect", "/w", "/r"});
    EXPECT_EQ(d->read_line(), "Removed connection from /w to /r");
    ASSERT_EQ(d->wait(), 0);
  }
  auto again = start({"vtloc", "disconnect", "/w", "/r"});
  EXPECT_EQ(again->wait(), 1);
  auto bad = start({"vtloc", "connect", "/w", "/nothere"});
  EXPECT_EQ(bad->wait(), 1);
  auto ping = start({"vtloc", "ping", "/r", "--json"});
  auto j = nlohmann::json::parse(ping->read_line());
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_EQ(ping->wait(), 0);
  writer->close_stdin();
  EXPECT_EQ(writer->wait(), 0);
}

TEST_F(YarpEnv, KilledReaderLeavesWriterAndOthersRunning) {
  auto r1 = start({"vtloc", "read", "/r1"});
  auto r2 = start({"vtloc", "read", "/r2", "--count", "100"});
  ASSERT_TRUE(wait_registered("/r1"));
  ASSERT_TRUE(wait_registered("/r2"));
  auto writer = start({"vtloc", "write", "/w", "/r1", "/r2"});
  for (int i = 0; i < 50; ++i) writer->write(line(i) + "\n");
  for (int i = 0; i < 50; ++i) ASSERT_EQ(r1->read_line(), printed(i));
  r1->signal(SIGKILL);  // dies without closing anything
  EXPECT_EQ(r1->wait(), 128 + SIGKILL);
  for (int i = 50; i < 100; ++i) writer->write(line(i) + "\n");
  writer->close_stdin();
  for (int i = 0; i < 100; ++i) ASSERT_EQ(r2->read_line(), printed(i)) << "message " << i;
  EXPECT_EQ(r2->wait(), 0);
  EXPECT_EQ(writer->wait(), 0);
}

TEST_F(YarpEnv, ReaderRestartedUnderSameNameCanBeReconnected) {
  auto writer = start({"vtloc", "write", "/w"});
  ASSERT_TRUE(wait_registered("/w"));
  NameClient nc(addr_);
  for (int round = 0; round < 2; ++round) {
    auto reader = start({"vtloc", "read", "/r"});
    ASSERT_TRUE(wait_registered("/r"));
    ASSERT_TRUE(connect_ports(nc, "/w", "/r").ok);
    writer->write("round " + std::to_string(round) + "\n");
    EXPECT_EQ(reader->read_line(), "round " + std::to_string(round));
    reader->signal(SIGTERM);
    EXPECT_EQ(reader->wait(), 0);
    ASSERT_TRUE(wait_unregistered("/r"));
  }
  writer->close_stdin();
  EXPECT_EQ(writer->wait(), 0);
}
