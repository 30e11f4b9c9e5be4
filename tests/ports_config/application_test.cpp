// Application XML loader: fields, expansion, nesting and error messages, against XML written here.
#include "vtloc/ports/application.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

#include "vtloc/ports/ini_error.h"

namespace vp = vtloc::ports;

namespace {

// The ConfigError message thrown while parsing xml, or "" when it parses.
std::string error_of(const std::string& xml) {
  try {
    vp::parse_application(xml, "test.xml");
  } catch (const vp::ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* kSpecExample = R"(<application>
  <name>Localizer Demo</name>
  <description>filter fed by a simulated sensor</description>
  <module>
    <name>sensor_sim</name>
    <parameters>--from sensor.ini --period 0.01</parameters>
    <node>localhost</node>
    <prefix>/sim</prefix>
    <environment>YARP_CLOCK=/clock;LOG_LEVEL=2</environment>
    <workdir>/opt/demo</workdir>
  </module>
  <module>
    <name>localizer</name>
    <parameters>--context localizer</parameters>
    <node>localhost</node>
    <dependencies><port timeout="10.0">/sim/sensor/data:o</port></dependencies>
  </module>
  <connection>
    <from>/sim/sensor/data:o</from>
    <to>/localizer/data:i</to>
    <protocol>tcp</protocol>
  </connection>
</application>
)";

}  // namespace

TEST(Application, ParsesTheReferenceExample) {
  const vp::Application app = vp::parse_application(kSpecExample, "demo.xml");
  EXPECT_EQ(app.name, "Localizer_Demo");  // spaces become '_'
  EXPECT_EQ(app.description, "filter fed by a simulated sensor");
  ASSERT_EQ(app.modules.size(), 2u);
  const vp::AppModule& sim = app.modules[0];
  EXPECT_EQ(sim.name, "sensor_sim");
  EXPECT_EQ(sim.parameters, "--from sensor.ini --period 0.01");
  EXPECT_EQ(sim.node, "localhost");
  EXPECT_EQ(sim.prefix, "/sim");
  ASSERT_EQ(sim.environment.size(), 2u);
  EXPECT_EQ(sim.environment[0], (std::pair<std::string, std::string>{"YARP_CLOCK", "/clock"}));
  EXPECT_EQ(sim.environment[1], (std::pair<std::string, std::string>{"LOG_LEVEL", "2"}));
  EXPECT_EQ(sim.workdir, "/opt/demo");
  EXPECT_EQ(sim.line, 4);
  const vp::AppModule& loc = app.modules[1];
  ASSERT_EQ(loc.dependencies.size(), 1u);
  EXPECT_EQ(loc.dependencies[0].port, "/sim/sensor/data:o");
  EXPECT_DOUBLE_EQ(loc.dependencies[0].timeout, 10.0);
  ASSERT_EQ(app.connections.size(), 1u);
  EXPECT_EQ(app.connections[0].from, "/sim/sensor/data:o");
  EXPECT_EQ(app.connections[0].to, "/localizer/data:i");
  EXPECT_EQ(app.connections[0].protocol, "tcp");
  EXPECT_FALSE(app.connections[0].persist);
}

TEST(Application, ExpandsEnvironmentAndVariables) {
  ::setenv("VTLOC_APP_TEST_DIR", "/data/run7", 1);
  const vp::Application app = vp::parse_application(R"(<application>
  <name>x</name>
  <var name="robot">icubSim</var>
  <module><name>m</name><parameters>--robot ${robot} --dir $ENV{VTLOC_APP_TEST_DIR}/out</parameters>
    <ensure><wait when="start">1.5</wait><wait when="stop">3</wait></ensure></module>
  <connection persist="true" qos="level:HIGH"><output external="true">/${robot}/a</output>
    <input>/b</input></connection>
</application>)",
                                                    "t.xml");
  ASSERT_EQ(app.modules.size(), 1u);
  EXPECT_EQ(app.modules[0].parameters, "--robot icubSim --dir /data/run7/out");
  EXPECT_DOUBLE_EQ(app.modules[0].wait_start, 1.5);
  EXPECT_DOUBLE_EQ(app.modules[0].wait_stop, 3.0);
  EXPECT_EQ(app.modules[0].node, "localhost");  // default when <node> is absent
  EXPECT_EQ(app.modules[0].restart, vp::AppModule::Restart::never);  // default
  ASSERT_EQ(app.connections.size(), 1u);
  EXPECT_EQ(app.connections[0].from, "/icubSim/a");
  EXPECT_TRUE(app.connections[0].from_external);
  EXPECT_FALSE(app.connections[0].to_external);
  EXPECT_TRUE(app.connections[0].persist);
  EXPECT_EQ(app.connections[0].qos, "level:HIGH");
}

TEST(Application, RestartPolicies) {
  auto policy = [](const std::string& ensure) {
    return vp::parse_application("<application><name>x</name><module><name>m</name><ensure>" +
                                     ensure + "</ensure></module></application>",
                                 "t.xml")
        .modules.at(0);
  };
  EXPECT_EQ(policy("<restart>on-failure</restart>").restart, vp::AppModule::Restart::on_failure);
  EXPECT_EQ(policy("<restart>on-failure</restart>").max_restarts, 5);
  const vp::AppModule always = policy("<restart max=\"0\">always</restart>");
  EXPECT_EQ(always.restart, vp::AppModule::Restart::always);
  EXPECT_EQ(always.max_restarts, 0);
  EXPECT_EQ(policy("<restart>never</restart>").restart, vp::AppModule::Restart::never);
  EXPECT_EQ(error_of("<application><name>a</name><module><name>m</name><ensure>"
                     "<restart>sometimes</restart></ensure></module></application>"),
            "test.xml:1: <restart>: expected never, on-failure or always, got 'sometimes'");
  EXPECT_EQ(error_of("<application><name>a</name><module><name>m</name><ensure>"
                     "<restart max=\"-1\">always</restart></ensure></module></application>"),
            "test.xml:1: <restart>: attribute max must be a count from 0 to 1000, got '-1'");
}

TEST(Application, ErrorsNameFileLineAndElement) {
  EXPECT_EQ(error_of("<application><name>a</name>\n<module><parameters>x</parameters></module>"
                     "</application>"),
            "test.xml:2: <module>: missing or empty <name> (the executable)");
  EXPECT_EQ(error_of("<application><name>a</name>\n\n<connection><from>/a</from></connection>"
                     "</application>"),
            "test.xml:3: <connection>: missing or empty <to>");
  EXPECT_EQ(error_of("<application><description>d</description></application>"),
            "test.xml:1: <application>: missing or empty <name>");
  EXPECT_EQ(error_of("<app><name>a</name></app>"),
            "test.xml:1: the root element must be <application>");
  EXPECT_EQ(error_of("<application><name>a</name>\n<module><name>m</name><paramters>x</paramters>"
                     "</module></application>"),
            "test.xml:2: <paramters>: unknown element inside <module>; did you mean 'parameters'?");
  EXPECT_EQ(error_of("<application><name>${nope}</name></application>"),
            "test.xml:1: <name>: undefined variable '${nope}'");
  ::unsetenv("VTLOC_APP_TEST_UNSET");
  EXPECT_EQ(error_of("<application><name>$ENV{VTLOC_APP_TEST_UNSET}</name></application>"),
            "test.xml:1: <name>: environment variable 'VTLOC_APP_TEST_UNSET' is not set");
  EXPECT_EQ(error_of("<application><name>a</name><module><name>m</name><dependencies>"
                     "<port timeout=\"soon\">/p</port></dependencies></module></application>"),
            "test.xml:1: <port>: expected a non-negative number of seconds, got 'soon'");
  EXPECT_EQ(error_of("<application><name>a</name><module><name>m</name>"
                     "<environment>A=1;B</environment></module></application>"),
            "test.xml:1: <environment>: expected NAME=value, got 'B'");
  // Malformed XML: tinyxml2's reason, with the line where parsing failed.
  const std::string bad = error_of("<application>\n<name>a</name>\n<module>\n</application>");
  EXPECT_EQ(bad.rfind("test.xml:", 0), 0u) << bad;
  EXPECT_NE(bad.find("malformed XML"), std::string::npos) << bad;
}

TEST(Application, LoadFileErrorsAndLimits) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("vtloc_app_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_THROW(vp::load_application(dir / "missing.xml"), vp::ConfigError);
  {
    std::ofstream big(dir / "big.xml");
    big << "<application><name>a</name><description>";
    big << std::string(vp::kMaxApplicationFileBytes, 'x') << "</description></application>";
  }
  try {
    vp::load_application(dir / "big.xml");
    ADD_FAILURE() << "oversized file accepted";
  } catch (const vp::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Application, FlattenPrefixesNestedApplications) {
  const vp::Application inner = vp::parse_application(R"(<application><name>inner</name>
  <module><name>cam</name><prefix>/left</prefix></module>
  <connection><from>/left/cam:o</from><to>/viewer:i</to></connection>
  <connection><from external="true">/robot/state:o</from><to>/left/cam/state:i</to></connection>
</application>)",
                                                      "inner.xml");
  const vp::Application outer = vp::parse_application(R"(<application><name>outer</name>
  <module><name>top</name></module>
  <application><name>inner</name><prefix>/r1</prefix></application>
</application>)",
                                                      "outer.xml");
  ASSERT_EQ(outer.applications.size(), 1u);
  const vp::Application flat = vp::flatten_application(outer, [&](const std::string& name) {
    EXPECT_EQ(name, "inner");
    return inner;
  });
  ASSERT_EQ(flat.modules.size(), 2u);
  EXPECT_EQ(flat.modules[0].prefix, "");
  EXPECT_EQ(flat.modules[1].prefix, "/r1/left");
  ASSERT_EQ(flat.connections.size(), 2u);
  EXPECT_EQ(flat.connections[0].from, "/r1/left/cam:o");
  EXPECT_EQ(flat.connections[0].to, "/r1/viewer:i");
  EXPECT_EQ(flat.connections[1].from, "/robot/state:o");  // external: not prefixed
  EXPECT_EQ(flat.connections[1].to, "/r1/left/cam/state:i");
}

// Expects flatten_application to throw a ConfigError whose message contains `needle`.
void expect_flatten_error(const vp::Application& app,
                          const std::function<vp::Application(const std::string&)>& resolve,
                          const std::string& needle) {
  try {
    vp::flatten_application(app, resolve);
    ADD_FAILURE() << "no ConfigError (wanted '" << needle << "')";
  } catch (const vp::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Application, FlattenRefusesCycles) {
  const vp::Application loop = vp::parse_application(
      "<application><name>loop</name><application><name>loop</name></application></application>",
      "loop.xml");
  int calls = 0;
  expect_flatten_error(
      loop,
      [&](const std::string&) {
        ++calls;
        return loop;
      },
      "includes itself: loop -> loop");
  EXPECT_EQ(calls, 1);  // refused at the first repetition, not at the depth bound
  // Through another application.
  const vp::Application a = vp::parse_application(
      "<application><name>a</name><application><name>b</name></application></application>",
      "a.xml");
  const vp::Application b = vp::parse_application(
      "<application><name>b</name><application><name>a</name></application></application>",
      "b.xml");
  expect_flatten_error(
      a, [&](const std::string& name) { return name == "a" ? a : b; },
      "includes itself: a -> b -> a");
}

TEST(Application, FlattenBoundsDepthAndFanOut) {
  // A chain a0 -> a1 -> ... deeper than the bound: no cycle, refused by depth.
  auto chain = [](const std::string& name) {
    const int level = std::stoi(name.substr(1));
    vp::Application app;
    app.name = name;
    app.applications.push_back({});
    app.applications.back().name = "a" + std::to_string(level + 1);
    return app;
  };
  expect_flatten_error(chain("a0"), chain,
                       "deeper than " + std::to_string(vp::kMaxApplicationNesting) + " levels");
  // Each level includes the next one ten times and has one module: 10^k modules at level k, a
  // DAG (no cycle) that is refused by the size bound instead of growing to 10^8.
  int calls = 0;
  auto fan = [&](const std::string& name) {
    ++calls;
    const int level = std::stoi(name.substr(1));
    vp::Application app;
    app.name = name;
    app.modules.push_back({});
    app.modules.back().name = "m";
    if (level < 7) {
      for (int i = 0; i < 10; ++i) {
        app.applications.push_back({});
        app.applications.back().name = "f" + std::to_string(level + 1);
        app.applications.back().prefix = "/" + std::to_string(i);
      }
    }
    return app;
  };
  expect_flatten_error(fan("f0"), fan,
                       "more than " + std::to_string(vp::kMaxFlattenedEntries) + " modules");
  EXPECT_LE(calls, 9);  // each name resolved once (f0 by the test, f1..f7 by the flattener)
  // Three levels of ten (1 + 10 + 100 + 1000 modules) stay under the bound and are all there.
  auto small = [&](const std::string& name) {
    vp::Application app = fan(name);
    if (std::stoi(name.substr(1)) >= 3) app.applications.clear();
    return app;
  };
  const vp::Application flat = vp::flatten_application(small("f0"), small);
  EXPECT_EQ(flat.modules.size(), 1111u);
  EXPECT_EQ(flat.modules.back().prefix, "/9/9/9");
}

TEST(Application, CommittedExampleParses) {
  const char* source = std::getenv("VTLOC_SOURCE_DIR");
  ASSERT_NE(source, nullptr);
  ::setenv("VTLOC_CONF_DIR", "/opt/vtloc/conf", 1);
  const vp::Application app =
      vp::load_application(std::filesystem::path(source) / "app" / "vtloc-example.xml");
  EXPECT_EQ(app.name, "vtloc_example");
  ASSERT_EQ(app.modules.size(), 2u);
  EXPECT_EQ(app.modules[0].environment.at(0).second, "/opt/vtloc/conf");
  EXPECT_EQ(app.connections.size(), 2u);
  for (const auto& c : app.connections) {
    EXPECT_EQ(c.from.front(), '/');
    EXPECT_EQ(c.to.front(), '/');
  }
}
