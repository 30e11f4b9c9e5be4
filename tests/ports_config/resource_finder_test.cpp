// ResourceFinder: command line over file, lookups, typed getters, key validation, using files
// and directories the tests create (the search order: rf_search_order_test.cpp).
#include "vtloc/ports/resource_finder.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "config_error.h"
#include "isolated_env.h"
#include "temp_dir.h"
#include "vtloc/ports/ini_command_line.h"
#include "vtloc/ports/ini_error.h"

namespace vp = vtloc::ports;

TEST(CommandLine, OptionsFlagsGroupsAndValues) {
  const vp::IniProperty p = vp::parse_command_line(
      {"--name", "/loc", "--verbose", "--list", "1", "2", "3", "--paren", "(4 5)", "--filter::n",
       "300", "--label", "two words", "--period", "0.5", "--neg", "-1"});
  EXPECT_EQ(p.keys(), (std::vector<std::string>{"name", "verbose", "list", "paren", "filter",
                                                "label", "period", "neg"}));
  EXPECT_EQ(p.lookup("name")->values.get(0).asString(), "/loc");
  EXPECT_TRUE(p.lookup("verbose")->values.empty());
  EXPECT_EQ(p.lookup("list")->values.toString(), "1 2 3");
  ASSERT_TRUE(p.lookup("paren")->values.get(0).isList());
  EXPECT_EQ(p.lookup("filter")->group->lookup("n")->values.get(0).asInt32(), 300);
  EXPECT_EQ(p.lookup("label")->values.size(), 1u);
  EXPECT_EQ(p.lookup("label")->values.get(0).asString(), "two words");
  EXPECT_DOUBLE_EQ(p.lookup("period")->values.get(0).asFloat64(), 0.5);
  EXPECT_EQ(p.lookup("neg")->values.get(0).asInt32(), -1);
  // As YARP (ini_yarp_golden_test.cpp): `--k=v` is one key, words before the first option
  // and after a bare `--` are ignored; each is warned.
  std::vector<std::string> warnings;
  const vp::IniProperty q =
      vp::parse_command_line({"stray", "--a", "1", "--", "lost", "--k=v"},
                             [&warnings](const std::string& w) { warnings.push_back(w); });
  EXPECT_EQ(q.keys(), (std::vector<std::string>{"a", "k=v"}));
  EXPECT_EQ(warnings, (std::vector<std::string>{
                          "<command line>: argument 1: 'stray' before the first --option is "
                          "ignored (as YARP ignores it)",
                          "<command line>: argument 5: 'lost' after a bare '--' is ignored (as "
                          "YARP ignores it)",
                          "<command line>: argument 6: '--k=v' is the option 'k=v' with no value, "
                          "as in YARP (write --key value)"}));
  EXPECT_EQ(error_of([] {
              vp::parse_command_line({"--a::", "1"});
            }),
            "<command line>: argument 1: empty key name");
}

TEST(ResourceFinder, CommandLineWinsOverFile) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  dir.write("cwd/mod.ini",
            "x 5\n"
            "y 6\n"
            "[filter]\n"
            "particles 300\n"
            "sigma 0.5\n");
  vp::ResourceFinder rf;
  rf.setDefault("z", vp::Value(9));
  rf.setDefault("x", vp::Value(1));  // defaults never win over file or command line
  ASSERT_TRUE(rf.configure({"--from", "mod.ini", "--x", "7", "--filter::sigma", "0.25", "--w"}));
  EXPECT_EQ(rf.find("x").asInt32(), 7);
  EXPECT_EQ(rf.find("y").asInt32(), 6);
  EXPECT_EQ(rf.find("z").asInt32(), 9);
  EXPECT_TRUE(rf.check("w"));
  EXPECT_TRUE(rf.find("w").isNull());
  EXPECT_FALSE(rf.check("nothere"));
  EXPECT_EQ(rf.check("nothere", vp::Value(3.5)).asFloat64(), 3.5);
  EXPECT_EQ(rf.findGroup("filter").toString(), "filter (particles 300) (sigma 0.25)");
  EXPECT_EQ(rf.findGroup("filter").find("particles").asInt32(), 300);
  EXPECT_TRUE(rf.findGroup("none").empty());
  EXPECT_EQ(rf.configFile(), (dir.path() / "cwd" / "mod.ini").string());
  const vp::ResourceFinder filter = rf.findNestedResourceFinder("filter");
  EXPECT_EQ(filter.getInt("particles", 0), 300);
  EXPECT_DOUBLE_EQ(filter.getDouble("sigma", 0.0), 0.25);
}

TEST(ResourceFinder, MissingUserConfigFails) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  vp::ResourceFinder rf;
  // A configuration error like any other: ConfigError, not false (ports' one error style).
  const std::string why = error_of([&] { rf.configure({"--from", "absent.ini"}); });
  EXPECT_EQ(why.rfind("<command line>: cannot find config file 'absent.ini'; searched: ", 0), 0u)
      << why;
  std::filesystem::create_directories(dir.path() / "cwd" / "adir.ini");
  vp::ResourceFinder not_a_file;  // a directory is not a config file
  EXPECT_NE(error_of([&] {
              not_a_file.configure({"--from", "adir.ini"});
            }).find("cannot find config file 'adir.ini'"),
            std::string::npos);
  vp::ResourceFinder with_default;  // a missing default config file is fine
  with_default.setDefaultConfigFile("absent.ini");
  EXPECT_TRUE(with_default.configure({"--a", "1"}));
  EXPECT_EQ(with_default.find("a").asInt32(), 1);
}

TEST(ResourceFinder, TypedGettersAndTheirErrors) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  dir.write("cwd/t.ini",
            "name /loc\n"
            "rate 30\n"
            "period 0.01\n"
            "flag true\n"
            "zero 0\n"
            "origin (1 2 3)\n"
            "flat 4 5\n"
            "word hello\n"
            "[g]\n"
            "k 1\n");
  vp::ResourceFinder rf;
  ASSERT_TRUE(rf.configure({"--from", "t.ini", "--cli", "abc"}));
  EXPECT_EQ(rf.getString("name", ""), "/loc");
  EXPECT_EQ(rf.getString("absent", "dflt"), "dflt");
  EXPECT_EQ(rf.getInt("rate", 0), 30);
  EXPECT_DOUBLE_EQ(rf.getDouble("rate", 0.0), 30.0);  // an integer is a number
  EXPECT_DOUBLE_EQ(rf.getDouble("period", 0.0), 0.01);
  EXPECT_TRUE(rf.getBool("flag", false));
  EXPECT_FALSE(rf.getBool("zero", true));
  EXPECT_EQ(rf.getDoubles("origin", {}, 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(rf.getDoubles("flat", {}), (std::vector<double>{4, 5}));
  EXPECT_EQ(rf.getDoubles("absent", {7}), (std::vector<double>{7}));
  const std::string file = (dir.path() / "cwd" / "t.ini").string();
  EXPECT_EQ(error_of([&] { rf.getDouble("word", 0); }),
            file + ":8: key 'word': expected a number, got 'hello'");
  EXPECT_EQ(error_of([&] { rf.getInt("period", 0); }),
            file + ":3: key 'period': expected an integer, got '0.0100000000000000002082'");
  EXPECT_EQ(error_of([&] { rf.getDouble("flat", 0); }),
            file + ":7: key 'flat': expected one value, got '4 5'");
  EXPECT_EQ(error_of([&] { rf.getDoubles("origin", {}, 2); }),
            file + ":6: key 'origin': expected 2 numbers, got '(1 2 3)'");
  EXPECT_EQ(error_of([&] { rf.getString("rate", ""); }),
            file + ":2: key 'rate': expected a string, got '30'");
  EXPECT_EQ(error_of([&] { rf.getDouble("cli", 0); }),
            "<command line>: key 'cli': expected a number, got 'abc'");
  EXPECT_EQ(error_of([&] { rf.getInt("g", 0); }),
            file + ":9: key 'g': expected one value, got a group");
  EXPECT_EQ(error_of([&] { rf.findNestedResourceFinder("g").requireInt("missing"); }),
            file +
                ": missing required key 'missing' in group [g] (set it in the config file or "
                "with --g::missing VALUE)");
  EXPECT_EQ(error_of([&] { rf.findNestedResourceFinder("rate"); }),
            file + ":2: 'rate' is a key, but a group [rate] is expected");
  EXPECT_EQ(rf.requireString("name"), "/loc");
}

TEST(ResourceFinder, UnknownKeysNameFileGroupAndSuggestion) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  dir.write("cwd/m.ini",
            "period 0.1\n"
            "[filter]\n"
            "particles 300\n"
            "sigmaa 0.5\n");
  vp::ResourceFinder rf;
  ASSERT_TRUE(rf.configure({"--from", "m.ini", "--context", "demo"}));
  const std::string file = (dir.path() / "cwd" / "m.ini").string();
  EXPECT_EQ(error_of([&] { rf.validateKeys({"period", "filter"}); }), "");  // from/context allowed
  EXPECT_EQ(error_of([&] {
              rf.validateGroup("filter", {"particles", "sigma"});
            }),
            file +
                ":4: unknown key 'sigmaa' in group [filter]; did you mean 'sigma'? (known "
                "keys: particles, sigma)");
  EXPECT_EQ(error_of([&] {
              rf.validateKeys({"perod", "filter"});
            }),
            file + ":1: unknown key 'period'; did you mean 'perod'? (known keys: perod, filter)");
  EXPECT_EQ(error_of([&] { rf.validateKeys({"period"}); }),
            file + ":2: unknown key 'filter' (known keys: period)");
  vp::ResourceFinder cli;
  ASSERT_TRUE(cli.configure({"--peroid", "1"}));
  EXPECT_EQ(error_of([&] { cli.validateKeys({"period"}); }),
            "<command line>: unknown key 'peroid'; did you mean 'period'? (known keys: period)");
}

// The findFile search order rule by rule: rf_search_order_test.cpp.

TEST(ResourceFinder, ContextFileAndIncludesThroughTheSearchPath) {
  TempDir dir;
  IsolatedEnv env(dir.path());
  dir.write("inst1/contexts/loc/loc.ini", "[include shared.ini]\nperiod 0.5\n");
  dir.write("project/shared.ini", "shared 1\n");  // found through the search path
  vp::ResourceFinder rf;
  rf.setDefaultContext("loc");
  rf.setDefaultConfigFile("loc.ini");
  ASSERT_TRUE(rf.configure(std::vector<std::string>{}));
  EXPECT_DOUBLE_EQ(rf.getDouble("period", 0), 0.5);
  EXPECT_EQ(rf.getInt("shared", 0), 1);
  // --context on the command line replaces the default context.
  dir.write("user/contexts/other/loc.ini", "period 0.25\n");
  vp::ResourceFinder other;
  other.setDefaultContext("loc");
  other.setDefaultConfigFile("loc.ini");
  ASSERT_TRUE(other.configure({"--context", "other"}));
  EXPECT_DOUBLE_EQ(other.getDouble("period", 0), 0.25);
  // argv form: the program name is skipped.
  const char* argv[] = {"prog", "--from", "loc.ini", "--period", "2"};
  vp::ResourceFinder from_argv;
  from_argv.setDefaultContext("loc");
  ASSERT_TRUE(from_argv.configure(5, argv));
  EXPECT_DOUBLE_EQ(from_argv.getDouble("period", 0), 2.0);
}

// The project's conf/ is found from any working directory (it was once a path relative to the
// build directory, so `build/bin/vtloc-simulator --from simulator.ini` failed from the source
// root).
TEST(ResourceFinder, ProjectConfFoundFromAnyWorkingDirectory) {
  const std::filesystem::path cwd = std::filesystem::current_path();
  ::unsetenv("VTLOC_CONF_DIR");
  for (const char* var :
       {"YARP_DATA_HOME", "YARP_CONFIG_HOME", "YARP_CONFIG_DIRS", "YARP_DATA_DIRS"})
    ::setenv(var, "/nonexistent-vtloc-test", 1);
  std::filesystem::current_path("/");
  vp::ResourceFinder rf;
  rf.setDefaultContext("vtloc");
  ASSERT_TRUE(rf.configure(std::vector<std::string>{}));
  const std::string found = rf.findFile("localizer.ini");
  std::filesystem::current_path(cwd);
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(std::filesystem::path(found).is_absolute()) << found;
  EXPECT_TRUE(std::filesystem::exists(found)) << found;
}
