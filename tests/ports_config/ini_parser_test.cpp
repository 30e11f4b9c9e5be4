// .ini parsing against hand-computed expectations from YARP's Property::fromConfig rules.
#include "vtloc/ports/ini_parser.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "temp_dir.h"
#include "vtloc/ports/ini_error.h"
#include "vtloc/ports/ini_suggest.h"

namespace vp = vtloc::ports;

namespace {

vp::IniProperty parse(const std::string& text) { return vp::parse_ini_text(text, "t.ini"); }

// The ConfigError message for `text`, or "" when it parses.
std::string error_of(const std::string& text, const vp::IniParseOptions& options = {}) {
  try {
    vp::parse_ini_text(text, "t.ini", options);
  } catch (const vp::ConfigError& e) {
    return e.what();
  }
  return "";
}

const vp::Bottle& values(const vp::IniProperty& p, const std::string& key) {
  const vp::IniEntry* e = p.lookup(key);
  if (e == nullptr) throw std::runtime_error("no key " + key);
  return e->values;
}

}  // namespace

TEST(IniParser, KeysValuesAndTypes) {
  const auto p = parse(
      "name /localizer\n"
      "period 0.01\n"
      "count 12\n"
      "hex 0x10\n"
      "several 1 2.5 three\n"
      "eq = 7\n"
      "tight = 8\n"
      "enabled true\n");
  EXPECT_EQ(values(p, "name").get(0).asString(), "/localizer");
  EXPECT_TRUE(values(p, "period").get(0).isFloat64());
  EXPECT_DOUBLE_EQ(values(p, "period").get(0).asFloat64(), 0.01);
  EXPECT_TRUE(values(p, "count").get(0).isInt32());
  EXPECT_EQ(values(p, "count").get(0).asInt32(), 12);
  EXPECT_EQ(values(p, "hex").get(0).asInt32(), 16);
  ASSERT_EQ(values(p, "several").size(), 3u);
  EXPECT_EQ(values(p, "several").get(0).asInt32(), 1);
  EXPECT_DOUBLE_EQ(values(p, "several").get(1).asFloat64(), 2.5);
  EXPECT_EQ(values(p, "several").get(2).asString(), "three");
  ASSERT_EQ(values(p, "eq").size(), 1u);  // the '=' is dropped
  EXPECT_EQ(values(p, "eq").get(0).asInt32(), 7);
  EXPECT_EQ(values(p, "tight").get(0).asInt32(), 8);
  EXPECT_TRUE(values(p, "enabled").get(0).isBool());
  EXPECT_EQ(p.keys(), (std::vector<std::string>{"name", "period", "count", "hex", "several", "eq",
                                                "tight", "enabled"}));
  EXPECT_EQ(p.lookup("name")->origin.line, 1);
  EXPECT_EQ(p.lookup("enabled")->origin.line, 8);
}

TEST(IniParser, WindowsLineEndingsAndByteOrderMark) {
  const auto p = parse(
      "\xEF\xBB\xBF"
      "a 1\r\nb two // c\r\n[g]\r\nk (1\r\n 2)\r\n");
  EXPECT_EQ(p.keys(), (std::vector<std::string>{"a", "b", "g"}));
  EXPECT_EQ(values(p, "a").get(0).asInt32(), 1);
  EXPECT_EQ(values(p, "b").get(0).asString(), "two");
  EXPECT_EQ(p.lookup("g")->group->lookup("k")->values.toString(), "(1 2)");
}

TEST(IniParser, CommentsAndQuoting) {
  const auto p = parse(
      "// a whole-line comment\n"
      "# another one\n"
      "a 1 // trailing\n"
      "b 2 # trailing after a blank\n"
      "c x#y\n"  // '#' not after a blank: part of the word
      "d \"quoted // not a comment # nor this\"\n"
      "e \"two words\" \"esc \\\"q\\\"\"\n"
      "f 3 ; 4\n"  // ';' is not a comment
      "   \n"
      "\t# indented comment\n");
  EXPECT_EQ(p.keys(), (std::vector<std::string>{"a", "b", "c", "d", "e", "f"}));
  EXPECT_EQ(values(p, "a").size(), 1u);
  EXPECT_EQ(values(p, "b").size(), 1u);
  EXPECT_EQ(values(p, "c").get(0).asString(), "x#y");
  EXPECT_EQ(values(p, "d").get(0).asString(), "quoted // not a comment # nor this");
  EXPECT_EQ(values(p, "e").get(0).asString(), "two words");
  EXPECT_EQ(values(p, "e").get(1).asString(), "esc \"q\"");
  ASSERT_EQ(values(p, "f").size(), 3u);
  EXPECT_EQ(values(p, "f").get(1).asString(), ";");
}

TEST(IniParser, ListsAndContinuationLines) {
  const auto p = parse(
      "origin (0.1 0.2 0.3)\n"
      "nested ((1 2) (3 4)) tail\n"
      "long (1 2\n"
      "      3 4) // closes on the next line\n"
      "after 5\n"
      "text \"first\n"
      "second\"\n");
  const vp::Value& origin = values(p, "origin").get(0);
  ASSERT_TRUE(origin.isList());
  ASSERT_EQ(origin.asList()->size(), 3u);
  EXPECT_DOUBLE_EQ(origin.asList()->get(2).asFloat64(), 0.3);
  const vp::Bottle& nested = values(p, "nested");
  ASSERT_EQ(nested.size(), 2u);
  EXPECT_EQ(nested.get(0).asList()->get(1).asList()->get(0).asInt32(), 3);
  EXPECT_EQ(nested.get(1).asString(), "tail");
  const vp::Value& long_list = values(p, "long").get(0);
  ASSERT_TRUE(long_list.isList());
  EXPECT_EQ(long_list.asList()->size(), 4u);
  EXPECT_EQ(p.lookup("after")->origin.line, 5);  // line numbers survive the continuation
  EXPECT_EQ(values(p, "text").get(0).asString(), "firstsecond");  // joined as YARP joins
}

TEST(IniParser, GroupsMergeAndTypedSections) {
  const auto p = parse(
      "top 1\n"
      "[filter]\n"
      "particles 300\n"
      "[sensor]\n"
      "rate 30\n"
      "[filter]\n"  // merges into the first [filter]
      "sigma 0.5\n"
      "particles 500\n"  // repeated in a group: the first wins, as YARP's findGroup finds it
      "[camera left]\n"
      "fov 60\n"
      "[camera right]\n"
      "fov 62\n");
  EXPECT_EQ(p.keys(),
            (std::vector<std::string>{"top", "filter", "sensor", "camera", "left", "right"}));
  const vp::IniEntry* filter = p.lookup("filter");
  ASSERT_TRUE(filter && filter->group);
  EXPECT_EQ(filter->group->keys(), (std::vector<std::string>{"particles", "sigma"}));
  EXPECT_EQ(filter->group->lookup("particles")->values.get(0).asInt32(), 300);
  EXPECT_EQ(values(p, "camera").toString(), "left right");
  EXPECT_EQ(p.lookup("right")->group->lookup("fov")->values.get(0).asInt32(), 62);
  // The YARP Bottle view: groups are sub-lists.
  EXPECT_EQ(vp::IniProperty::entry_bottle(*filter).toString(),
            "filter (particles 300) (sigma 0.5)");
}

TEST(IniParser, VariablesFromEnvironmentConfigPathAndKeys) {
  ::setenv("VTLOC_INI_TEST_ROBOT", "icubSim", 1);
  const auto p = vp::parse_ini_text(
      "robot $VTLOC_INI_TEST_ROBOT\n"
      "port /${VTLOC_INI_TEST_ROBOT}/cam\n"
      "dir $(CONFIG_PATH)/meshes\n"
      "base 10\n"
      "copy $base\n"
      "price \\$5\n"
      "[g]\n"
      "base 20\n"
      "inner ${base}\n",
      "/some/where/t.ini");
  EXPECT_EQ(values(p, "robot").get(0).asString(), "icubSim");
  EXPECT_EQ(values(p, "port").get(0).asString(), "/icubSim/cam");
  EXPECT_EQ(values(p, "dir").get(0).asString(), "/some/where/meshes");
  EXPECT_EQ(values(p, "copy").get(0).asInt32(), 10);
  EXPECT_EQ(values(p, "price").get(0).asString(), "$5");
  // Only top-level keys are variables (YARP looks in the Property, not in the open group).
  EXPECT_EQ(p.lookup("g")->group->lookup("inner")->values.get(0).asInt32(), 10);
  ::unsetenv("VTLOC_INI_TEST_UNSET");
  EXPECT_EQ(error_of("a 1\nb $VTLOC_INI_TEST_UNSET\n"), "");  // empty, warned
}

// Texts YARP reads without a word (an unterminated string, a stray ')', [a b c], [g] x) load as
// YARP reads them, warned (ini_yarp_golden_test.cpp); what remains an error names file and line.
TEST(IniParser, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of("k 1\n[k]\n"), "t.ini:2: group [k] has the name of a key defined at t.ini:1");
  EXPECT_EQ(error_of("[include a b c d]\n"),
            "t.ini:1: expected [include FILE], [include SECTION FILE], [include TYPE SECTION "
            "FILE] or [import CONTEXT FILE]");
}

TEST(IniParser, HardLimits) {
  vp::IniParseOptions small;
  small.limits.max_line_bytes = 64;
  small.limits.max_depth = 4;
  small.limits.max_file_bytes = 1000;
  EXPECT_EQ(error_of("a 1\nb " + std::string(100, 'x') + "\n", small),
            "t.ini:2: line longer than 64 bytes");
  EXPECT_EQ(error_of("a (((((1)))))\n", small),
            "t.ini:1: bad line: bottle text: lists nested too deeply (at byte 6)");
  EXPECT_EQ(error_of(std::string(1001, '\n'), small), "t.ini: file larger than 1000 bytes");
  EXPECT_EQ(error_of("a (((((1)))))\n"), "");  // the default depth limit allows it
}

TEST(IniParser, IncludesNextToTheFileAndThroughTheResolver) {
  TempDir dir;
  dir.write("common.ini", "shared 1\nover 1\n[net]\nport 10000\n");
  dir.write("cam.ini", "fov 60\n");
  dir.write("ctx/found.ini", "from_context yes\n");
  const std::string main = dir.write("main.ini",
                                     "over 0\n"
                                     "[include common.ini]\n"
                                     "after_include 1\n"  // goes to the top level
                                     "[include cameras left cam.ini]\n"
                                     "[import myctx found.ini]\n"
                                     "[net]\n"
                                     "host localhost\n");
  vp::IniParseOptions options;
  options.resolve = [&](const std::string& context, const std::string& name) {
    return context == "myctx" ? (dir.path() / "ctx" / name).string() : std::string();
  };
  const auto p = vp::parse_ini_file(main, options);
  EXPECT_EQ(values(p, "shared").get(0).asInt32(), 1);
  EXPECT_EQ(values(p, "over").get(0).asInt32(), 1);  // the included file came later
  EXPECT_TRUE(p.lookup("after_include") && !p.lookup("after_include")->group);
  EXPECT_EQ(values(p, "cameras").toString(), "left");
  EXPECT_EQ(p.lookup("left")->group->lookup("fov")->values.get(0).asInt32(), 60);
  EXPECT_EQ(values(p, "from_context").get(0).asString(), "yes");
  EXPECT_EQ(vp::IniProperty::entry_bottle(*p.lookup("net")).toString(),
            "net (port 10000) (host localhost)");
  EXPECT_EQ(p.lookup("shared")->origin.file, (dir.path() / "common.ini").string());

  dir.write("loop.ini", "[include loop.ini]\n");
  const std::string err = [&] {
    try {
      vp::parse_ini_file(dir.path() / "loop.ini");
    } catch (const vp::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(err.find("includes nested deeper than 8 levels"), std::string::npos) << err;
  EXPECT_NE(error_of("[include nowhere.ini]\n").find("cannot find included file 'nowhere.ini'"),
            std::string::npos);
}

TEST(IniSuggest, EditDistanceAndSuggestions) {
  // Textbook Levenshtein distances.
  EXPECT_EQ(vp::edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(vp::edit_distance("flaw", "lawn"), 2u);
  EXPECT_EQ(vp::edit_distance("", "abc"), 3u);
  EXPECT_EQ(vp::edit_distance("same", "same"), 0u);
  const std::vector<std::string> keys = {"period", "particles", "sigma", "name"};
  EXPECT_EQ(vp::closest_match("peroid", keys), "period");  // a swap is two edits; 6/3 = 2 allowed
  EXPECT_EQ(vp::closest_match("PERIOD", keys), "period");  // case only
  EXPECT_EQ(vp::closest_match("sigm", keys), "sigma");
  EXPECT_EQ(vp::closest_match("colour", keys), "");  // nothing plausible
  EXPECT_EQ(vp::did_you_mean("nme", keys), "; did you mean 'name'?");
  EXPECT_EQ(vp::did_you_mean("zzz", keys), "");
}
