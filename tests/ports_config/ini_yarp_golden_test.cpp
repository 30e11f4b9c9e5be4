// Golden: .ini texts read by a real YARP 3.12.3 (Property::fromConfigFile, then toString(),
// printed by a throwaway client built against /work/yarp-ref; YARP is not needed to run this
// test). vtloc's parser must give the same Property: top-level keys in YARP's (sorted) order,
// each entry as YARP's Bottle. The environment the YARP run had: VTLOC_GOLD_ROBOT=icubSim,
// VTLOC_GOLD_EMPTY set and empty, VTLOC_UNDEF_X unset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "vtloc/ports/ini_command_line.h"
#include "vtloc/ports/ini_parser.h"

namespace vp = vtloc::ports;

namespace {

struct Golden {
  const char* name;
  const char* ini;
  const char* yarp;  // YARP's Property::toString()
};

// clang-format off
const Golden kGolden[] = {
    {"bracket_vocab", "a [ok] 1\n",
     "(a [ok] 1)"},
    {"comment_cont", "a (1 // c\n 2)\nb 3\n",
     "(a) (b 3)"},
    {"comment_quote", "a \"x \\\" // y\" z\nb 1\n",
     "(a) (b 1)"},
    {"cont_backslash", "a 1 \\\n2\nb 3\n",
     "(a 1 2) (b 3)"},
    {"cont_list", "a (1 2\n3 4)\nb 5\n",
     "(a (1 23 4)) (b 5)"},
    {"cont_quote", "t \"first\nsecond\"\nu 1\n",
     "(t firstsecond) (u 1)"},
    {"cr", "a 1\r\nb 2\r\n",
     "(a 1) (b 2)"},
    {"dup_top", "k 1\nk 2\n",
     "(k 2)"},
    {"env", "robot $VTLOC_GOLD_ROBOT\nport /${VTLOC_GOLD_ROBOT}/cam\ne x$VTLOC_GOLD_EMPTY y\nVTLOC_GOLD_EMPTY 5\nf $VTLOC_GOLD_EMPTY\n",
     "(VTLOC_GOLD_EMPTY 5) (e x y) (f 5) (port \"/icubSim/cam\") (robot icubSim)"},
    {"eq", "a=1\nb = 2\nc =3\nd= 4\ne = f = g\nh =\n",
     "(\"a=1\") (b 2) (c \"=3\") (\"d=\" 4) (e f \"=\" g) (h)"},
    {"esc_dollar", "price \\$5\n",
     "(price \"$5\")"},
    {"group_key_sp", "[g]\nk = 1\nj=2\n",
     "(g (k 1) (\"j=2\"))"},
    {"hash", "#c\na 1 #c\nb x#y\nc 1#\n",
     "(a 1) (b \"x#y\") (c \"1#\")"},
    {"header_empty", "[g]\nk 1\n[]\nt 2\n",
     "(g (k 1)) (t 2)"},
    {"header_spaces", "[ g ]\nk 1\n",
     "(\" g \" (k 1))"},
    {"header_three", "[a b c]\nk 1\n",
     "(\"a b c\" (k 1))"},
    {"header_trailing", "[g] trailing words\nb 2\n[h]x\nc 3\n",
     "(g (b 2)) (h (c 3))"},
    {"lone_dollar", "price 5$ x\nq $\nr a$-b\n",
     "(price 5 x) (q) (r a-b)"},
    {"semicolon", "a 1 ; 2\n",
     "(a 1 \";\" 2)"},
    {"stray_close_brace", "a 1}\nb 2\n",
     "(a)"},
    {"stray_eof", "b 3\na 1 2)\n",
     "(a 1) (b 3)"},
    {"stray_list_eof", "b 3\na (1 2))\n",
     "(a) (b 3)"},
    {"stray_paren", "a 1 2)\nb 3\nc (1 2))\n",
     "(a 1 \"2)b 3c (1\")"},
    {"stray_then_open", "a 1)\nb (2 3)\nc 4\n",
     "(a \"1)b (2\")"},
    {"stray_word", "a x)y z\n",
     "(a)"},
    {"unbalanced", "a 1\nb (1 2\nc 3\n",
     "(a 1) (b)"},
    {"undef", "a $VTLOC_UNDEF_X b\nc ${VTLOC_UNDEF_X}d\ne $(VTLOC_UNDEF_X)\n",
     "(a b) (c d) (e)"},
    {"unterminated", "a 1\nb \"open\nc 3\n",
     "(a 1) (b)"},
    {"unterminated_mid", "a 1 \"open x\nb 2\nc \"3\nd 4\n",
     "(a 1 \"open xb 2c \\\"\") (d 4)"},
    {"var_group", "base 10\n[g]\nbase 20\ninner $base\n[h]\nx $base\n",
     "(base 10) (g (base 20) (inner 10)) (h (x 10))"},
    {"var_string", "name \"a b\"\nx $name\nlist (1 2)\ny $list\n",
     "(list (1 2)) (name \"a b\") (x a b) (y 1 2)"},
    {"yarpvar", "a $__YARP__\n",
     "(a 1)"},
};
// clang-format on

// Property::toString(): the entries sorted by key (a std::map), each a list.
std::string yarp_to_string(const vp::IniProperty& p) {
  std::vector<const vp::IniEntry*> sorted;
  for (const auto& e : p.entries()) sorted.push_back(&e);
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->key < b->key; });
  std::string out;
  for (const auto* e : sorted) {
    if (!out.empty()) out += ' ';
    out.append("(").append(vp::IniProperty::entry_bottle(*e).toString()).append(")");
  }
  return out;
}

struct Parsed {
  vp::IniProperty property;
  std::vector<std::string> warnings;
};

Parsed parse(const std::string& text) {
  Parsed out;
  vp::IniParseOptions options;
  options.warn = [&out](const std::string& w) { out.warnings.push_back(w); };
  out.property = vp::parse_ini_text(text, "t.ini", options);
  return out;
}

class IniYarpGolden : public ::testing::Test {
 protected:
  void SetUp() override {
    ::setenv("VTLOC_GOLD_ROBOT", "icubSim", 1);
    ::setenv("VTLOC_GOLD_EMPTY", "", 1);
    ::unsetenv("VTLOC_UNDEF_X");
  }
};

}  // namespace

TEST_F(IniYarpGolden, SameResultAsYarp) {
  for (const Golden& g : kGolden) {
    const Parsed p = parse(g.ini);
    EXPECT_EQ(yarp_to_string(p.property), g.yarp) << g.name << ":\n" << g.ini;
  }
}

TEST_F(IniYarpGolden, TrapsAreWarnedOnceEach) {
  const auto warnings = [](const char* text) { return parse(text).warnings; };
  EXPECT_TRUE(warnings("a 1\nb = 2\n[g]\nk (1 2\n 3)\n").empty());
  ASSERT_EQ(warnings("a=1\n").size(), 1u);
  EXPECT_EQ(warnings("a=1\n")[0],
            "t.ini:1: 'a=1' is one key with no value in YARP (an '=' needs blanks around it: "
            "`k = v`)");
  ASSERT_EQ(warnings("a (1 2\n3 4)\n").size(), 1u);
  EXPECT_EQ(warnings("a (1 2\n3 4)\n")[0].rfind("t.ini:2: line 2 continues", 0), 0u);
  ASSERT_EQ(warnings("a $VTLOC_UNDEF_X\n").size(), 1u);
  EXPECT_EQ(warnings("a $VTLOC_UNDEF_X\n")[0],
            "t.ini:1: undefined variable '$VTLOC_UNDEF_X' expands to nothing (as in YARP)");
  EXPECT_EQ(warnings("a 5$ x\n").size(), 1u);
  ASSERT_EQ(warnings("[g]\nk 1\nk 2\n").size(), 1u);
  EXPECT_EQ(warnings("[g]\nk 1\nk 2\n")[0],
            "t.ini:3: 'k' repeated in a group: the first, from line 2, wins (YARP's findGroup "
            "finds the first)");
  EXPECT_EQ(warnings("[g] x\n").size(), 1u);
  EXPECT_EQ(warnings("  [g]\n").size(), 0u);        // a key "[g]": legal, if odd
  EXPECT_EQ(warnings("b 3\na 1 2)\n").size(), 2u);  // left open; the dropped "2)"
}

// Where YARP's Bottle keeps the first item's type (a key that is a vocab, a number or a list)
// or keeps the later duplicates of a group, compared by what a lookup gives.
TEST_F(IniYarpGolden, KeysOfOtherTypesAndGroupDuplicates) {
  // YARP: "(g (k 1) (k 2) (k 4) (m 5)) (h (k 3))"; findGroup("g").find("k") is 1, m is 5.
  const Parsed dup = parse("[g]\nk 1\nk 2\n[h]\nk 3\n[g]\nk 4\nm 5\n");
  EXPECT_EQ(yarp_to_string(dup.property), "(g (k 1) (m 5)) (h (k 3))");
  // YARP: "(a 1) (b 2) ([g])": the indented header is a key with no value.
  const Parsed indented = parse("a 1\n  [g]\nb 2\n");
  EXPECT_EQ(indented.property.keys(), (std::vector<std::string>{"a", "[g]", "b"}));
  EXPECT_EQ(indented.property.lookup("[g]")->values.size(), 0u);
  // YARP: "(a 1) (b 2) ([g])" for "a\t1\n\t[g]\nb\t2\n" too.
  EXPECT_EQ(parse("a\t1\n\t[g]\nb\t2\n").property.keys(),
            (std::vector<std::string>{"a", "[g]", "b"}));
  // YARP: "(1 2)" and "((1 2) 3) (k 1)": the key is the first item's text.
  EXPECT_EQ(parse("1 2\n").property.lookup("1")->values.toString(), "2");
  EXPECT_EQ(parse("(1 2) 3\nk 1\n").property.lookup("1 2")->values.toString(), "3");
}

TEST_F(IniYarpGolden, CommandLineAsYarp) {
  // YARP's fromCommand (argv[0] skipped), printed by toString():
  //   x --k=v --a 1 2               -> (a 1 2) ("k=v")
  //   pre1 pre2 --a 1 -- b c --d 4  -> (a 1) (d 4)
  //   --a=1 2 --b = 3               -> ("a=1" 2) (b "=" 3)
  std::vector<std::string> warnings;
  const auto warn = [&warnings](const std::string& w) { warnings.push_back(w); };
  EXPECT_EQ(yarp_to_string(vp::parse_command_line({"x", "--k=v", "--a", "1", "2"}, warn)),
            "(a 1 2) (\"k=v\")");
  EXPECT_EQ(warnings.size(), 2u);
  EXPECT_EQ(yarp_to_string(vp::parse_command_line(
                {"pre1", "pre2", "--a", "1", "--", "b", "c", "--d", "4"}, warn)),
            "(a 1) (d 4)");
  EXPECT_EQ(yarp_to_string(vp::parse_command_line({"--a=1", "2", "--b", "=", "3"}, warn)),
            "(\"a=1\" 2) (b \"=\" 3)");
}
