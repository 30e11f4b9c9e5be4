// vtloc-manager as a process: it starts the localizer from an application file (dependency
// wait, prefix, connections with their protocols), the localizer localises a simulated cloud
// sent through a managed connection, and SIGINT stops everything. Also: nodes without a node
// server and unmet dependencies are refused, environment/workdir reach the child, a module that
// ignores SIGTERM is killed after the grace period, and the committed application files load and
// run.
#include <nlohmann/json.hpp>

#include "module_fixture.h"

using namespace vtloc::test;
using namespace std::chrono_literals;

namespace {

// The last line of `out` that parses as a JSON object.
nlohmann::json last_json(const std::string& out) {
  nlohmann::json j;
  std::size_t start = 0;
  while (start < out.size()) {
    const std::size_t end = std::min(out.find('\n', start), out.size());
    const std::string line = out.substr(start, end - start);
    if (!line.empty() && line.front() == '{') {
      try {
        j = nlohmann::json::parse(line);
      } catch (const std::exception&) {
      }
    }
    start = end + 1;
  }
  return j;
}

}  // namespace

TEST_F(ModuleEnv, ManagerRunsTheLocalizerThatLocalizesThroughManagedConnections) {
  const auto app = write_file("localization.xml", R"(<application>
  <name>modules test</name>
  <module>
    <name>vtloc-localizer</name>
    <parameters>--filter::particles 100 --name tloc</parameters>
    <node>localhost</node>
    <prefix>/lab</prefix>
    <environment>VTLOC_PORTS_LOG=warn</environment>
    <dependencies><port timeout="30">/sensor/cloud:o</port></dependencies>
  </module>
  <connection><from>/sensor/cloud:o</from><to>/lab/tloc/cloud:i</to><protocol>tcp</protocol></connection>
  <connection><from>/lab/tloc/estimate:o</from><to>/viewer/estimate:i</to><protocol>fast_tcp</protocol></connection>
  <connection><from>/sensor/cloud:o</from><to>/lab/tloc/cloud:i</to><protocol>mcast</protocol></connection>
</application>
)");
  auto manager = start({"vtloc-manager", "--application", app.string(), "--run", "--connect",
                        "--stop-after", "150", "--grace", "10", "--json"});
  // The localizer waits for its dependency.
  std::this_thread::sleep_for(500ms);
  EXPECT_FALSE(vp::NameClient(addr_).query("/lab/tloc/rpc"));
  vp::Port sensor;
  sensor.open("/sensor/cloud:o", port_options());
  vp::BufferedPort<vp::Bottle> viewer;
  viewer.open("/viewer/estimate:i", port_options());
  ASSERT_TRUE(wait_registered("/lab/tloc/rpc"));
  ASSERT_TRUE(wait_connected(addr_, "/sensor/cloud:o", "/lab/tloc/cloud:i"));
  ASSERT_TRUE(wait_connected(addr_, "/lab/tloc/estimate:o", "/viewer/estimate:i"));

  const vg::Pose truth = box_truth();
  ASSERT_TRUE(sensor.write(to_point_cloud(visible_box_cloud(truth, 1000, 0.005, 21))));
  auto rpc = rpc_client("/lab/tloc/rpc");
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  const vp::Bottle r = call(*rpc, "localize");
  ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
  const PoseError e = pose_error(*pose_from(r, 1), truth);
  std::printf("localize via the manager: %.2f mm, %.2f deg\n", 1000 * e.translation_m,
              e.rotation_deg);
  EXPECT_LT(e.translation_m, 0.01);
  EXPECT_LT(e.rotation_deg, 5.0);
  vp::Bottle* published = read_within(viewer);
  ASSERT_NE(published, nullptr);
  EXPECT_LT(pose_error(*pose_from(*published, 0), truth).translation_m, 0.01);

  manager->signal(SIGINT);
  std::string out, line;
  while (!(line = manager->read_line(60000)).empty()) out += line + "\n";
  EXPECT_EQ(manager->wait(), 0) << out;
  EXPECT_TRUE(wait_unregistered("/lab/tloc/rpc"));
  const nlohmann::json j = last_json(out);
  ASSERT_TRUE(j.is_object()) << out;
  EXPECT_EQ(j["modules"][0]["state"], "stopped");
  EXPECT_EQ(j["modules"][0]["detail"], "exit 0");
  EXPECT_TRUE(j["connections"][0]["connected"].get<bool>());
  EXPECT_TRUE(j["connections"][1]["connected"].get<bool>());
  EXPECT_FALSE(j["connections"][2]["connected"].get<bool>());
  EXPECT_NE(j["connections"][2]["detail"].get<std::string>().find("not supported"),
            std::string::npos);
}

// The pid a port announced (the name server's "process" property); 0 when unknown.
long announced_pid(const vp::NameServerAddress& addr, const std::string& port) {
  for (const std::string& line : vp::NameClient(addr).command("get " + port + " process")) {
    const std::size_t eq = line.rfind("= ");
    if (eq != std::string::npos) return std::atol(line.c_str() + eq + 2);
  }
  return 0;
}

TEST_F(ModuleEnv, ManagerRestartsADeadModuleAndKeepsItsConnectionsUp) {
  const auto app = write_file("keep.xml", R"(<application><name>keep</name>
  <module><name>vtloc</name><parameters>rpcserver /m/echo --echo</parameters>
    <ensure><restart max="2">on-failure</restart></ensure></module>
  <connection><from>/test/src:o</from><to>/m/echo</to><protocol>tcp</protocol></connection>
</application>
)");
  vp::Port src;
  src.open("/test/src:o", port_options());
  auto manager = start({"vtloc-manager", "--application", app.string(), "--run", "--connect",
                        "--stop-after", "300", "--json"});
  ASSERT_TRUE(wait_registered("/m/echo"));
  ASSERT_TRUE(wait_connected(addr_, "/test/src:o", "/m/echo"));
  auto echoes = [&] {
    vp::Bottle reply;
    return src.write(vp::Bottle::fromString("hello 1"), reply) && reply.toString() == "hello 1";
  };
  EXPECT_TRUE(echoes());

  // Cut by someone else: made again within the manager's next check (about 1 s).
  ASSERT_TRUE(vp::disconnect_ports(vp::NameClient(addr_), "/test/src:o", "/m/echo").ok);
  EXPECT_TRUE(wait_connected(addr_, "/test/src:o", "/m/echo")) << "the connection stayed cut";

  // The module dies (kill -9): restarted, and the connection goes to the new process.
  const long first = announced_pid(addr_, "/m/echo");
  ASSERT_GT(first, 0);
  ASSERT_EQ(::kill(static_cast<pid_t>(first), SIGKILL), 0);
  bool restarted = false;
  for (int i = 0; i < scaled_attempts(400) && !restarted; ++i) {
    const long now = announced_pid(addr_, "/m/echo");
    restarted = now > 0 && now != first;
    if (!restarted) std::this_thread::sleep_for(25ms);
  }
  ASSERT_TRUE(restarted) << "the module was not started again";
  bool delivered = false;
  for (int i = 0; i < scaled_attempts(200) && !delivered; ++i) {
    delivered = echoes();
    if (!delivered) std::this_thread::sleep_for(50ms);
  }
  EXPECT_TRUE(delivered) << "the connection was not made to the restarted module";

  manager->signal(SIGINT);
  std::string out, line;
  while (!(line = manager->read_line(60000)).empty()) out += line + "\n";
  manager->wait();
  const nlohmann::json j = last_json(out);
  ASSERT_TRUE(j.is_object()) << out;
  EXPECT_EQ(j["modules"][0]["restarts"], 1);
  EXPECT_EQ(j["modules"][0]["state"], "stopped");
}

TEST_F(ModuleEnv, ManagerRefusesUnservedNodesAndUnmetDependencies) {
  const std::string manager = (bin_ / "vtloc-manager").string();
  const auto remote = write_file("remote.xml", R"(<application><name>remote</name>
  <module><name>vtloc-localizer</name><node>icub-gpu</node></module>
</application>)");
  auto [rc, out] = run_captured(manager + " --application " + remote.string() + " --run");
  EXPECT_EQ(rc, 1);
  // No node server /icub-gpu is registered: refused before anything starts.
  EXPECT_NE(out.find("vtloc-run --server /icub-gpu"), std::string::npos) << out;
  EXPECT_EQ(out.find("started"), std::string::npos) << out;

  // --connect alone starts nothing (a module's node is then irrelevant) and makes connections.
  vp::Port a;
  a.open("/a:o", port_options());
  vp::BufferedPort<vp::Bottle> b;
  b.open("/b:i", port_options());
  const auto wiring = write_file("wiring.xml", R"(<application><name>wiring</name>
  <module><name>vtloc-localizer</name><node>icub-gpu</node></module>
  <connection><from>/a:o</from><to>/b:i</to><protocol>text_ack</protocol></connection>
</application>)");
  std::tie(rc, out) = run_captured(manager + " --application " + wiring.string() + " --connect");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_EQ(vp::connection_carrier(vp::NameClient(addr_), "/a:o", "/b:i").value_or(""), "text_ack");
  EXPECT_EQ(out.find("started"), std::string::npos) << out;

  const auto marker = home_ / "started.txt";
  const auto unmet = write_file("unmet.xml", R"(<application><name>unmet</name>
  <module><name>sh</name><parameters>-c "touch )" +
                                                 marker.string() + R"("</parameters>
    <node>localhost</node>
    <dependencies><port timeout="0.5">/never/there</port></dependencies>
  </module>
</application>)");
  std::tie(rc, out) = run_captured(manager + " --application " + unmet.string() + " --run --json");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(out.find("/never/there"), std::string::npos) << out;
  EXPECT_EQ(last_json(out)["modules"][0]["state"], "failed") << out;
  EXPECT_FALSE(std::filesystem::exists(marker));

  std::tie(rc, out) = run_captured(manager + " --bogus");
  EXPECT_EQ(rc, 2);
  std::tie(rc, out) = run_captured(manager + " --application " + (home_ / "none.xml").string());
  EXPECT_EQ(rc, 1);
  EXPECT_NE(out.find("none.xml"), std::string::npos) << out;
}

TEST_F(ModuleEnv, ManagerPassesEnvironmentWorkdirAndPrefixAndKillsAfterGrace) {
  const std::string manager = (bin_ / "vtloc-manager").string();
  std::filesystem::create_directories(home_ / "work");
  const auto env = write_file("env.xml", R"(<application><name>env</name>
  <var name="greeting">hello there</var>
  <module><name>sh</name>
    <parameters>-c "pwd > seen.txt; echo \"$FOO\" >> seen.txt; echo $YARP_PORT_PREFIX >> seen.txt"</parameters>
    <node>127.0.0.1</node>
    <prefix>/pre</prefix>
    <environment>FOO=${greeting};BAR=2</environment>
    <workdir>)" + (home_ / "work").string() +
                                             R"(</workdir>
  </module>
</application>)");
  auto [rc, out] = run_captured(manager + " --application " + env.string() + " --run --json");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_EQ(last_json(out)["modules"][0]["state"], "exited") << out;
  std::ifstream seen(home_ / "work" / "seen.txt");
  std::string cwd, foo, prefix;
  std::getline(seen, cwd);
  std::getline(seen, foo);
  std::getline(seen, prefix);
  EXPECT_EQ(std::filesystem::path(cwd), home_ / "work");
  EXPECT_EQ(foo, "hello there");
  EXPECT_EQ(prefix, "/pre");

  // A module that ignores SIGTERM is killed after the grace period.
  const auto stubborn = write_file("stubborn.xml", R"(<application><name>stubborn</name>
  <module><name>sh</name><parameters>-c "trap '' TERM; sleep 60"</parameters>
    <node>localhost</node></module>
</application>)");
  std::tie(rc, out) = run_captured(manager + " --application " + stubborn.string() +
                                   " --run --stop-after 0.5 --grace 0.5 --json");
  EXPECT_EQ(rc, 1) << out;
  EXPECT_EQ(last_json(out)["modules"][0]["state"], "killed") << out;
  EXPECT_NE(out.find("SIGKILL"), std::string::npos) << out;
}

TEST_F(ModuleEnv, CommittedApplicationsLoadAndTheLocalizationOneRuns) {
  const std::string manager = (bin_ / "vtloc-manager").string();
  const char* source_dir = std::getenv("VTLOC_SOURCE_DIR");
  ASSERT_NE(source_dir, nullptr);
  const std::filesystem::path source = source_dir;
  ::setenv("VTLOC_CONF_DIR", (source / "conf").c_str(), 1);
  for (const char* file : {"vtloc-localization.xml", "vtloc-example.xml"}) {
    auto [rc, out] = run_captured(manager + " --application " + (source / "app" / file).string());
    EXPECT_EQ(rc, 0) << file << ": " << out;
    EXPECT_NE(out.find("vtloc-localizer"), std::string::npos) << out;
  }
  // The localization application comes up, accepts its sensor connection and stops on SIGTERM.
  vp::Port camera;
  camera.open("/depthCamera/cloud:o", port_options());
  auto m =
      start({"vtloc-manager", "--application", (source / "app" / "vtloc-localization.xml").string(),
             "--run", "--connect", "--connect-timeout", "3", "--stop-after", "150"});
  ASSERT_TRUE(wait_registered("/vtloc-localizer/rpc"));
  ASSERT_TRUE(wait_connected(addr_, "/depthCamera/cloud:o", "/vtloc-localizer/cloud:i"));
  auto rpc = rpc_client("/vtloc-localizer/rpc");
  EXPECT_EQ(call(*rpc, "status").get(0).asString(), "ok");
  m->signal(SIGTERM);
  EXPECT_EQ(m->wait(), 0);
  EXPECT_TRUE(wait_unregistered("/vtloc-localizer/rpc"));
}

TEST_F(ModuleEnv, TheExampleApplicationPrintsEstimatesThroughItsReader) {
  const char* source_dir = std::getenv("VTLOC_SOURCE_DIR");
  ASSERT_NE(source_dir, nullptr);
  const std::filesystem::path source = source_dir;
  ::setenv("VTLOC_CONF_DIR", (source / "conf").c_str(), 1);
  vp::Port sensor;
  sensor.open("/demo/sensor/cloud:o", port_options());
  // The reader (`vtloc read`) inherits the manager's stdout: its lines come out here.
  auto m = start({"vtloc-manager", "--application", (source / "app" / "vtloc-example.xml").string(),
                  "--run", "--connect", "--stop-after", "150"});
  ASSERT_TRUE(wait_registered("/vtloc-localizer/rpc"));
  ASSERT_TRUE(wait_connected(addr_, "/demo/sensor/cloud:o", "/vtloc-localizer/cloud:i"));
  ASSERT_TRUE(wait_connected(addr_, "/vtloc-localizer/estimate:o", "/demo/estimate:i"));
  const vg::Pose truth = box_truth();
  ASSERT_TRUE(sensor.write(to_point_cloud(visible_box_cloud(truth, 1000, 0.005, 5))));
  auto rpc = rpc_client("/vtloc-localizer/rpc");
  ASSERT_TRUE(wait_status(*rpc, "clouds", 1));
  ASSERT_EQ(call(*rpc, "localize").get(0).asString(), "ok");
  const std::string line = m->read_line(30000);
  const auto printed = pose_from(vp::Bottle::fromString(line), 0);
  ASSERT_TRUE(printed) << "'" << line << "'";
  const PoseError e = pose_error(*printed, truth);
  std::printf("example application, printed estimate: %.2f mm, %.2f deg\n", 1000 * e.translation_m,
              e.rotation_deg);
  EXPECT_LT(e.translation_m, 0.01);
  EXPECT_LT(e.rotation_deg, 5.0);
  m->signal(SIGINT);
  EXPECT_EQ(m->wait(), 0);
  EXPECT_TRUE(wait_unregistered("/vtloc-localizer/rpc"));
  EXPECT_TRUE(wait_unregistered("/demo/estimate:i"));
}

TEST_F(ModuleEnv, ManagerFlattensNestedApplicationsAndChecksRpcDependencies) {
  const std::string manager = (bin_ / "vtloc-manager").string();
  vp::RpcServer service;
  service.setHandler([](const vp::Bottle& request, vp::Bottle& reply) {
    reply.addVocab32(request.get(0).asString() == "ping" ? "ok" : "no");
  });
  service.open("/svc/rpc", port_options());
  const auto seen = home_ / "prefix.txt";
  write_file("inner.xml", R"(<application><name>inner</name>
  <module><name>sh</name><parameters>-c "echo $YARP_PORT_PREFIX > )" +
                              seen.string() +
                              R"("</parameters>
    <node>localhost</node><prefix>/cam</prefix>
    <dependencies><port timeout="10" request="ping" reply="ok">/svc/rpc</port></dependencies>
  </module>
</application>)");
  const auto outer = write_file("outer.xml", R"(<application><name>outer</name>
  <application><name>inner</name><prefix>/left</prefix></application>
</application>)");
  auto [rc, out] = run_captured(manager + " --application " + outer.string() + " --run --json");
  EXPECT_EQ(rc, 0) << out;
  std::ifstream in(seen);
  std::string prefix;
  std::getline(in, prefix);
  EXPECT_EQ(prefix, "/left/cam");  // the include's prefix goes before the module's

  // The same dependency with a reply the service never gives: not met, nothing started.
  std::filesystem::remove(seen);
  const auto wrong = write_file("wrong.xml", R"(<application><name>wrong</name>
  <module><name>sh</name><parameters>-c "touch )" +
                                                 seen.string() + R"("</parameters>
    <node>localhost</node>
    <dependencies><port timeout="0.5" request="ping" reply="ready">/svc/rpc</port></dependencies>
  </module>
</application>)");
  std::tie(rc, out) = run_captured(manager + " --application " + wrong.string() + " --run");
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("expected 'ready'"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(seen));
}

TEST_F(ModuleEnv, TheSimulationApplicationLocalizesTheSimulatedBox) {
  if (!std::filesystem::exists(bin_ / "vtloc-simulator")) GTEST_SKIP() << "no vtloc-simulator";
  const char* source_dir = std::getenv("VTLOC_SOURCE_DIR");
  ASSERT_NE(source_dir, nullptr);
  const std::filesystem::path source = source_dir;
  auto m =
      start({"vtloc-manager", "--application", (source / "app" / "vtloc-simulation.xml").string(),
             "--run", "--connect", "--stop-after", "150"});
  ASSERT_TRUE(wait_registered("/vtloc-simulator/rpc"));
  ASSERT_TRUE(wait_registered("/vtloc-localizer/rpc"));
  ASSERT_TRUE(wait_connected(addr_, "/vtloc-simulator/cloud:o", "/vtloc-localizer/cloud:i"));
  auto sim = rpc_client("/vtloc-simulator/rpc");
  auto loc = rpc_client("/vtloc-localizer/rpc");
  ASSERT_TRUE(wait_status(*loc, "clouds", 2));  // the simulator's clouds flow from the start
  // The simulator's ground truth (the object rests on the table during the localisation).
  const vp::Bottle truth_group = call(*sim, "status").findGroup("ground_truth");
  ASSERT_EQ(truth_group.size(), 8u) << truth_group.toString();
  vg::Pose truth;
  truth.position = {truth_group.get(1).asFloat64(), truth_group.get(2).asFloat64(),
                    truth_group.get(3).asFloat64()};
  truth.orientation =
      Eigen::Quaterniond(truth_group.get(7).asFloat64(), truth_group.get(4).asFloat64(),
                         truth_group.get(5).asFloat64(), truth_group.get(6).asFloat64())
          .normalized();
  const vp::Bottle r = call(*loc, "localize");
  ASSERT_EQ(r.get(0).asString(), "ok") << r.toString();
  const PoseError e = pose_error(*pose_from(r, 1), truth);
  std::printf("simulation application: %.2f mm, %.2f deg (%s)\n", 1000 * e.translation_m,
              e.rotation_deg, r.toString().c_str());
  EXPECT_LT(e.translation_m, 0.01);
  EXPECT_LT(e.rotation_deg, 5.0);
  m->signal(SIGINT);
  EXPECT_EQ(m->wait(), 0);
  EXPECT_TRUE(wait_unregistered("/vtloc-simulator/rpc"));
  EXPECT_TRUE(wait_unregistered("/vtloc-localizer/rpc"));
}
