// vtloc-run, the yarprun-compatible node server: the requests `yarp run --on /NODE` and
// yarpmanager's YarpBroker send, answered with yarprun's replies (YARP 3.12.3 Run.cpp); its
// registration (`yarprun true`, listed by `runners`); children stopped with it; and
// vtloc-manager starting, watching and stopping a module on a node through it.
#include <signal.h>

#include <nlohmann/json.hpp>

#include "module_fixture.h"
#include "vtloc/ports/run_protocol.h"

using namespace vtloc::test;
using namespace std::chrono_literals;

namespace {

vp::Bottle ask(const std::string& node, const std::string& text) {
  return vtloc::ports::run::RunClient(node).request(vp::Bottle::fromString(text));
}

bool eventually_not_running(const std::string& node, const std::string& tag) {
  for (int i = 0; i < scaled_attempts(200); ++i) {
    if (ask(node, "(isrunning " + tag + ")").get(0).asString() == "not running") return true;
    std::this_thread::sleep_for(25ms);
  }
  return false;
}

bool process_exists(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0; }

}  // namespace

TEST_F(ModuleEnv, NodeServerAnswersAsYarprun) {
  auto node = start({"vtloc-run", "--server", "/node1"});
  ASSERT_TRUE(wait_registered("/node1"));
  const vp::NameClient names(addr_);
  // yarprun's registration, as `yarp name get /node1 yarprun` and `yarp name runners` see it.
  bool listed = false;
  for (int i = 0; i < 100 && !listed; ++i) {
    for (const std::string& line : names.command("runners"))
      listed = listed || line.find("/node1") != std::string::npos;
    if (!listed) std::this_thread::sleep_for(20ms);
  }
  EXPECT_TRUE(listed);

  std::filesystem::create_directories(home_ / "work");
  const std::string cmd = R"(sh -c "echo $FOO $BAZ > seen.txt; exec sleep 30")";
  vp::Bottle start_request;
  const auto group = [&start_request](const char* key, const std::string& value) {
    vp::Bottle& g = start_request.addList();
    g.addString(key);
    g.addString(value);
  };
  group("cmd", cmd);
  group("as", "t1");
  group("workdir", (home_ / "work").string());
  group("env", "FOO=bar;BAZ=two");
  const vp::Bottle started = vtloc::ports::run::RunClient("/node1").request(start_request);
  ASSERT_EQ(started.size(), 2u) << started.toString();
  const long pid = started.get(0).asInt64();
  ASSERT_GT(pid, 0) << started.toString();
  EXPECT_EQ(started.get(1).asString(),
            "STARTED: server=/node1 alias=t1 cmd=" + cmd + " pid=" + std::to_string(pid) + "\n");
  for (int i = 0; i < 200 && file_text(home_ / "work" / "seen.txt").empty(); ++i)
    std::this_thread::sleep_for(10ms);
  EXPECT_EQ(file_text(home_ / "work" / "seen.txt"), "bar two\n");  // workdir and env

  EXPECT_EQ(ask("/node1", "(isrunning t1)").toString(), "running");
  const vp::Bottle ps = ask("/node1", "(ps)");
  ASSERT_EQ(ps.size(), 1u) << ps.toString();
  const vp::Bottle* line = ps.get(0).asList();
  ASSERT_NE(line, nullptr);
  EXPECT_EQ(line->find("pid").asInt64(), pid);
  EXPECT_EQ(line->find("tag").asString(), "t1");
  EXPECT_EQ(line->find("status").asString(), "running");
  EXPECT_EQ(line->find("cmd").asString(), cmd);
  EXPECT_EQ(line->find("env").asString(), "FOO=bar;BAZ=two");

  // The same alias while it runs, a program that does not exist, and nonsense are refused.
  vp::Bottle again = ask("/node1", "(cmd \"sleep 1\") (as t1)");
  EXPECT_EQ(again.get(0).asInt64(), -1);
  EXPECT_NE(again.get(1).asString().find("alias t1 is running already"), std::string::npos);
  vp::Bottle missing = ask("/node1", "(cmd \"no-such-program-vtloc\") (as t2)");
  EXPECT_EQ(missing.get(0).asInt64(), -1);
  // As a real yarprun answered the same request (YARP 3.12.3, 2026-12-24).
  EXPECT_EQ(missing.get(1).asString(),
            "ABORTED: server=/node1 alias=t2 cmd=no-such-program-vtloc\nCan't execute command "
            "because No such file or directory\n");
  vp::Bottle unknown = ask("/node1", "(hello world)");
  EXPECT_EQ(unknown.get(0).asInt64(), -1);
  EXPECT_NE(unknown.get(1).asString().find("unknown request"), std::string::npos);
  EXPECT_EQ(ask("/node1", "(kill nobody 9)").toString(), "\"kill FAILED\"");
  EXPECT_EQ(ask("/node1", "(kill t1 0)").toString(), "\"kill FAILED\"");
  const std::string which = ask("/node1", "(which sh)").get(0).asString();
  EXPECT_EQ(std::filesystem::path(which).filename(), "sh") << which;
  EXPECT_TRUE(std::filesystem::path(which).is_absolute()) << which;

  EXPECT_EQ(ask("/node1", "(sigterm t1)").toString(), "\"sigterm OK\"");
  EXPECT_TRUE(eventually_not_running("/node1", "t1"));
  EXPECT_FALSE(process_exists(pid));
  EXPECT_EQ(ask("/node1", "(sigterm t1)").toString(), "\"sigterm FAILED\"");

  // Ending the server ends what it started.
  const long orphan = ask("/node1", "(cmd \"sleep 60\") (as t3)").get(0).asInt64();
  ASSERT_GT(orphan, 0);
  EXPECT_EQ(ask("/node1", "(exit)").toString(), "\"exit OK\"");
  EXPECT_EQ(node->wait(), 0);
  for (int i = 0; i < 200 && process_exists(orphan); ++i) std::this_thread::sleep_for(10ms);
  EXPECT_FALSE(process_exists(orphan));
}

TEST_F(ModuleEnv, ManagerRunsAModuleOnANodeServer) {
  auto node = start({"vtloc-run", "--server", "/node1"});
  ASSERT_TRUE(wait_registered("/node1"));
  const auto app = write_file("remote.xml", R"(<application><name>remote</name>
  <module><name>vtloc</name><parameters>read /remote/in</parameters>
    <node>node1</node><prefix>/lab</prefix></module>
</application>)");
  std::pair<int, std::string> result;
  std::thread manager([&] {
    result = run_captured((bin_ / "vtloc-manager").string() + " --application " + app.string() +
                          " --run --stop-after 4 --grace 5 --json");
  });
  // The node started it (with the prefix as YARP_PORT_PREFIX); the manager sees it running.
  const bool registered = wait_registered("/lab/remote/in");
  manager.join();
  ASSERT_TRUE(registered);
  const auto& [rc, out] = result;
  EXPECT_EQ(rc, 0) << out;
  const auto begin = out.rfind("\n{");
  ASSERT_NE(begin, std::string::npos) << out;
  const nlohmann::json report =
      nlohmann::json::parse(out.substr(begin + 1, out.find('\n', begin + 1) - begin - 1));
  EXPECT_EQ(report["modules"][0]["state"], "stopped") << out;
  EXPECT_EQ(report["modules"][0]["node"], "node1");
  EXPECT_NE(out.find("on /node1 as remote:0:vtloc"), std::string::npos) << out;
  // Stopped through the node: its port is gone and the node runs nothing.
  EXPECT_TRUE(wait_unregistered("/lab/remote/in"));
  std::size_t listed = 1;
  for (int i = 0; i < scaled_attempts(100) && listed > 0; ++i) {
    listed = ask("/node1", "(ps)").size();  // an ended process is listed until reaped (0.2 s)
    if (listed > 0) std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(listed, 0u);
  node->signal(SIGTERM);
  EXPECT_EQ(node->wait(), 0);
}
