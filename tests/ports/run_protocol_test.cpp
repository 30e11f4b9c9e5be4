// yarprun's protocol pieces: the command split of Run's parseArguments (spaces; "..." keeps its
// spaces and loses its quotes), the env list, and the STARTED/ABORTED texts of
// Run::executeCmd (YARP 3.12.3, src/libYARP_run/src/yarp/run/Run.cpp).
#include "vtloc/ports/run_protocol.h"

#include <gtest/gtest.h>

using namespace vtloc::ports::run;
using Words = std::vector<std::string>;

TEST(RunProtocol, CommandSplitAsParseArguments) {
  EXPECT_EQ(split_command("vtloc-localizer --name loc"),
            (Words{"vtloc-localizer", "--name", "loc"}));
  EXPECT_EQ(split_command("a  b   c"), (Words{"a", "b", "c"}));
  EXPECT_EQ(split_command(R"(sh -c "echo hi there")"), (Words{"sh", "-c", "echo hi there"}));
  // A quote becomes a space: it also ends the word before it and starts a new one after.
  EXPECT_EQ(split_command(R"(x"y z"w)"), (Words{"x", "y z", "w"}));
  EXPECT_EQ(split_command(R"(a "" b)"), (Words{"a", "b"}));
  // Single quotes, backslashes and tabs are ordinary characters.
  EXPECT_EQ(split_command("echo 'a b'"), (Words{"echo", "'a", "b'"}));
  EXPECT_EQ(split_command("p a\\ b\tc"), (Words{"p", "a\\", "b\tc"}));
  EXPECT_TRUE(split_command("   ").empty());
}

TEST(RunProtocol, EnvironmentPieces) {
  using Env = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(split_environment("A=1;B=two words;C="),
            (Env{{"A", "1"}, {"B", "two words"}, {"C", ""}}));
  EXPECT_EQ(split_environment("junk;=x;D=a=b;"), (Env{{"D", "a=b"}}));
  EXPECT_TRUE(split_environment("").empty());
}

TEST(RunProtocol, StartedAndAbortedTexts) {
  EXPECT_EQ(started_text("/node1", "t1", "sleep 30", 4242),
            "STARTED: server=/node1 alias=t1 cmd=sleep 30 pid=4242\n");
  EXPECT_EQ(
      aborted_text("/node1", "t2", "nope", "Can't execute command because No such file"),
      "ABORTED: server=/node1 alias=t2 cmd=nope\nCan't execute command because No such file\n");
}
