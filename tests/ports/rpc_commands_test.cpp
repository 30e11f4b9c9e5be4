// The command table of module RPCs: dispatch by first word, help from the same rows, stop words
// passed on, unknown commands refused, a malformed table refused when it is built.
#include "vtloc/ports/rpc_commands.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "vtloc/ports/rpc_reply.h"

namespace vtloc::ports {
namespace {

rpc::CommandTable make_table(std::string& last) {
  return rpc::CommandTable({
      {"status", "status: the state",
       [&](const Bottle&, Bottle& r) {
         last = "status";
         rpc::ok(r);
       }},
      {"set", "set N: a value",
       [&](const Bottle& c, Bottle& r) {
         last = "set " + c.get(1).toString();
         rpc::ok(r);
       }},
  });
}

TEST(RpcCommands, DispatchesByFirstWordOnly) {
  std::string last;
  const rpc::CommandTable table = make_table(last);
  Bottle reply;
  EXPECT_TRUE(table.dispatch(Bottle("set 7"), reply));
  EXPECT_EQ(last, "set 7");
  EXPECT_EQ(reply.toString(), "[ok]");
  EXPECT_TRUE(table.dispatch(Bottle("[set] 8"), reply));  // a vocab head selects too
  EXPECT_EQ(last, "set 8");
  last.clear();
  EXPECT_TRUE(table.dispatch(Bottle("statusx"), reply));  // no prefix match
  EXPECT_EQ(last, "");
  EXPECT_EQ(reply.get(0).asString(), "fail");
  EXPECT_TRUE(table.dispatch(Bottle(), reply));
  EXPECT_EQ(reply.get(0).asString(), "fail");
}

TEST(RpcCommands, HelpListsEveryRowInOrder) {
  std::string last;
  const rpc::CommandTable table = make_table(last);
  Bottle reply;
  EXPECT_TRUE(table.dispatch(Bottle("help"), reply));
  EXPECT_EQ(reply.toString(),
            "[many] \"help: this list\" \"status: the state\" \"set N: a value\" "
            "\"quit: stop the module\"");
  EXPECT_EQ(last, "");
}

TEST(RpcCommands, StopWordsArePassedOnUntouched) {
  std::string last;
  const rpc::CommandTable table = make_table(last);
  for (const char* w : {"quit", "bye", "exit"}) {
    Bottle reply("untouched");
    EXPECT_FALSE(table.dispatch(Bottle(w), reply)) << w;
    EXPECT_EQ(reply.toString(), "untouched");
  }
}

TEST(RpcCommands, MalformedTablesAreRefused) {
  auto noop = [](const Bottle&, Bottle&) {};
  EXPECT_THROW(rpc::CommandTable({{"", "x", noop}}), std::invalid_argument);
  EXPECT_THROW(rpc::CommandTable({{"help", "x", noop}}), std::invalid_argument);
  EXPECT_THROW(rpc::CommandTable({{"quit", "x", noop}}), std::invalid_argument);
  EXPECT_THROW(rpc::CommandTable({{"a", "x", nullptr}}), std::invalid_argument);
  EXPECT_THROW(rpc::CommandTable({{"a", "x", noop}, {"a", "y", noop}}), std::invalid_argument);
}

}  // namespace
}  // namespace vtloc::ports
