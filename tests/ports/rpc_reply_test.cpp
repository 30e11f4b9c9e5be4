// The module RPC conventions: reply shapes, the command word, the stop words of basicRespond and
// the bounded echo of an unknown command.
#include "vtloc/ports/rpc_reply.h"

#include <gtest/gtest.h>

#include <string>

namespace vtloc::ports {
namespace {

TEST(RpcReply, ShapesReplaceWhatWasThere) {
  Bottle reply("stale 1 2");
  rpc::ok(reply);
  EXPECT_EQ(reply.toString(), "[ok]");
  rpc::fail(reply, "no cloud yet");
  EXPECT_EQ(reply.toString(), "[fail] \"no cloud yet\"");
  rpc::many(reply, {"help: this list", "quit: stop"});
  EXPECT_EQ(reply.toString(), "[many] \"help: this list\" \"quit: stop\"");
}

TEST(RpcReply, PairsKeepTheirTypes) {
  Bottle reply;
  rpc::ok(reply);
  rpc::add_pair(reply, "mesh", std::string("box.off"));
  rpc::add_pair(reply, "mode", "idle");
  rpc::add_pair(reply, "time_s", 0.25);
  rpc::add_pair(reply, "steps", std::uint64_t{7});
  rpc::add_pair(reply, "particles", 300);
  ASSERT_EQ(reply.size(), 6u);
  EXPECT_TRUE(reply.get(1).asList()->get(1).isString());
  EXPECT_TRUE(reply.get(2).asList()->get(1).isString());
  EXPECT_TRUE(reply.get(3).asList()->get(1).isFloat64());
  EXPECT_EQ(reply.get(4).asList()->get(1).asInt64(), 7);
  EXPECT_EQ(reply.get(5).asList()->get(1).asInt64(), 300);
}

TEST(RpcReply, CommandWordAndStopWords) {
  EXPECT_EQ(rpc::command_word(Bottle("status 1")), "status");
  EXPECT_EQ(rpc::command_word(Bottle("[help]")), "help");  // a vocab
  EXPECT_EQ(rpc::command_word(Bottle("42 status")), "");
  EXPECT_EQ(rpc::command_word(Bottle("(status)")), "");
  EXPECT_EQ(rpc::command_word(Bottle()), "");
  for (const char* w : {"bye", "quit", "quitnow", "exit", "exit!"})
    EXPECT_TRUE(rpc::is_stop_word(w)) << w;
  for (const char* w : {"", "by", "qui", "status", "byebye", "ex"})
    EXPECT_FALSE(rpc::is_stop_word(w)) << w;
}

TEST(RpcReply, UnknownCommandEchoIsBounded) {
  Bottle reply;
  rpc::fail_unknown(reply, Bottle());
  EXPECT_EQ(reply.get(1).asString(), "empty command (send help for the list)");
  rpc::fail_unknown(reply, Bottle("frobnicate 1 2"));
  EXPECT_EQ(reply.get(1).asString(), "unknown command 'frobnicate' (send help for the list)");
  rpc::fail_unknown(reply, Bottle(std::string(5000, 'x')));
  ASSERT_EQ(reply.size(), 2u);
  EXPECT_LT(reply.get(1).asString().size(), 100u);  // a peer cannot make the reply grow
}

}  // namespace
}  // namespace vtloc::ports
