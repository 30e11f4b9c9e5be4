// Text form of Bottles against YARP's parsing and printing rules (protocol reference §4.1).
#include <gtest/gtest.h>

#include <cmath>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/errors.h"

using namespace vtloc::ports;

TEST(BottleText, ParsesTokenTypes) {
  Bottle b =
      Bottle::fromString("1 -7 0x10 5000000000 2.5 1e3 -inf nan hello \"x y\" [go] {1 2 255}");
  ASSERT_EQ(b.size(), 12u);
  EXPECT_TRUE(b.get(0).isInt32());
  EXPECT_EQ(b.get(1).asInt32(), -7);
  EXPECT_EQ(b.get(2).asInt32(), 16);
  EXPECT_TRUE(b.get(3).isInt64());
  EXPECT_EQ(b.get(3).asInt64(), 5000000000LL);
  EXPECT_TRUE(b.get(4).isFloat64());
  EXPECT_EQ(b.get(4).asFloat64(), 2.5);
  EXPECT_EQ(b.get(5).asFloat64(), 1000.0);
  EXPECT_TRUE(std::isinf(b.get(6).asFloat64()) && b.get(6).asFloat64() < 0);
  EXPECT_TRUE(std::isnan(b.get(7).asFloat64()));
  EXPECT_TRUE(b.get(8).isString());
  EXPECT_EQ(b.get(9).asString(), "x y");
  EXPECT_TRUE(b.get(10).isVocab32());
  EXPECT_EQ(b.get(10).asVocabCode(), 'g' + ('o' << 8));
  EXPECT_TRUE(b.get(11).isBlob());
  EXPECT_EQ(b.get(11).asBlob(), std::string("\x01\x02\xff", 3));
}

TEST(BottleText, SeparatorsAndNesting) {
  Bottle b = Bottle::fromString("a,b\t(1 (2 3))\r\n c");
  ASSERT_EQ(b.size(), 4u);
  ASSERT_TRUE(b.get(2).isList());
  const Bottle& l = *b.get(2).asList();
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l.get(1).asList()->get(1).asInt32(), 3);
  EXPECT_EQ(b.toString(), "a b (1 (2 3)) c");
}

TEST(BottleText, BoolsAndNull) {
  Bottle b = Bottle::fromString("true false null");
  EXPECT_EQ(b.get(0).asVocabCode(), '1');
  EXPECT_EQ(b.get(1).asVocabCode(), 0);
  EXPECT_TRUE(b.get(0).isBool());
  EXPECT_TRUE(b.get(0).asBool());
  EXPECT_EQ(b.toString(), "true false [null]");
}

TEST(BottleText, QuotingRules) {
  EXPECT_EQ(quote_if_needed("hello"), "hello");
  EXPECT_EQ(quote_if_needed("a_b.c-d"), "a_b.c-d");
  EXPECT_EQ(quote_if_needed(""), "\"\"");
  EXPECT_EQ(quote_if_needed("true"), "\"true\"");
  EXPECT_EQ(quote_if_needed("1abc"), "\"1abc\"");
  EXPECT_EQ(quote_if_needed("-x"), "\"-x\"");
  EXPECT_EQ(quote_if_needed("/r"), "\"/r\"");
  EXPECT_EQ(quote_if_needed("x y"), "\"x y\"");
  EXPECT_EQ(quote_if_needed("a\"b\\c"), "\"a\\\"b\\\\c\"");
  // The admin replies carry \r\n inside the string, printed as the 4 characters \r\n.
  EXPECT_EQ(quote_if_needed("Added\r\n"), "\"Added\\r\\n\"");
}

TEST(BottleText, AdminReplyGoldenText) {
  Bottle reply;
  reply.addInt32(0);
  reply.addString("Added connection from /w to tcp://r\r\n");
  EXPECT_EQ(reply.toString(), "0 \"Added connection from /w to tcp://r\\r\\n\"");
  Bottle back = Bottle::fromString(reply.toString());
  EXPECT_EQ(back, reply);
}

TEST(BottleText, FloatPrintingAsYarp) {
  EXPECT_EQ(Bottle::fromString("3.0").toString(), "3.0");
  EXPECT_EQ(Bottle::fromString("2.5").toString(), "2.5");
  EXPECT_EQ(Bottle::fromString("0.1").toString(), "0.100000000000000005551");
  EXPECT_EQ(Bottle::fromString("-inf").toString(), "-inf");
  EXPECT_EQ(Bottle::fromString("1e22").get(0).asFloat64(), 1e22);
}

TEST(BottleText, EscapesInStrings) {
  Bottle b = Bottle::fromString(R"("a\nb\r\0c\\\"")");
  EXPECT_EQ(b.get(0).asString(), std::string("a\nb\r\0c\\\"", 8));
  EXPECT_EQ(Bottle::fromString(b.toString()), b);
}

TEST(BottleText, VocabLengthDependsOnDialect) {
  Bottle v3 = Bottle::fromString("[senddata]", Dialect::yarp3);
  EXPECT_TRUE(v3.get(0).isVocab32());
  EXPECT_EQ(v3.toString(), "[send]");
  Bottle v4 = Bottle::fromString("[senddata]", Dialect::yarp4);
  EXPECT_TRUE(v4.get(0).isVocab64());
  EXPECT_EQ(v4.toString(), "[senddata]");
  EXPECT_EQ(Bottle::fromString("[abcdefghij]", Dialect::yarp4).toString(), "[abcdefgh]");
}

TEST(BottleText, RoundTripMixed) {
  const char* text = "1 2.5 [ok] (a b) {1 2} \"x y\" (nested (deep (er 5)))";
  Bottle b = Bottle::fromString(text);
  EXPECT_EQ(b.toString(), "1 2.5 [ok] (a b) {1 2} \"x y\" (nested (deep (er 5)))");
  EXPECT_EQ(Bottle::fromString(b.toString()), b);
}

TEST(BottleText, FindAndGroups) {
  Bottle b = Bottle::fromString("name /foo (width 640) (height 480) (list 1 2 3)");
  EXPECT_EQ(b.find("name").asString(), "/foo");
  EXPECT_EQ(b.find("width").asInt32(), 640);
  EXPECT_TRUE(b.find("nothere").isNull());
  EXPECT_EQ(b.findGroup("list").size(), 4u);
  EXPECT_TRUE(b.check("height"));
  EXPECT_FALSE(b.check("depth"));
}

TEST(BottleText, ErrorsNamePositionAndReason) {
  try {
    Bottle::fromString("a (b c");
    FAIL() << "expected ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.offset(), 2u);
    EXPECT_NE(std::string(e.what()).find("unbalanced '('"), std::string::npos);
  }
  EXPECT_THROW(Bottle::fromString("a )"), ParseError);
  EXPECT_THROW(Bottle::fromString("\"open"), ParseError);
  // YARP 3.12.3 accepts "[go" (as [g]) and "{1 2 256}", "{1 x}" (bytes cut to 8 bits, non-numbers
  // 0): see bottle_text_yarp_test.cpp. Only the 4.x dialect's strict parser rejects them.
  EXPECT_THROW(Bottle::fromString("[go", Dialect::yarp4), ParseError);
  EXPECT_THROW(Bottle::fromString("{1 2 256}", Dialect::yarp4), ParseError);
  EXPECT_THROW(Bottle::fromString("{1 x}", Dialect::yarp4), ParseError);
}

TEST(BottleText, DepthLimit) {
  std::string deep(100, '(');
  deep += std::string(100, ')');
  EXPECT_THROW(Bottle::fromString(deep), ParseError);
  std::string ok(60, '(');
  ok += std::string(60, ')');
  EXPECT_NO_THROW(Bottle::fromString(ok));
}

TEST(BottleText, NeedsMoreLines) {
  EXPECT_TRUE(bottle_text_needs_more("a (b"));
  EXPECT_TRUE(bottle_text_needs_more("\"a b"));
  EXPECT_TRUE(bottle_text_needs_more("a \\"));
  EXPECT_TRUE(bottle_text_needs_more("{1 2"));
  EXPECT_FALSE(bottle_text_needs_more("a (b) \"c)\""));
}

// The incremental scanner (fed the pieces a text carrier reads, line by line) decides as a
// whole-text scan does, on random texts of brackets, quotes, backslashes and newlines; the
// reference here is an independent, index-based scan of the whole text.
TEST(BottleText, IncrementalScannerMatchesAWholeTextScan) {
  auto reference = [](const std::string& t) {
    int depth = 0;
    bool quoted = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] == '\\') {
        if (i + 1 == t.size()) return true;
        ++i;
      } else if (quoted) {
        quoted = t[i] != '"';
      } else if (t[i] == '"') {
        quoted = true;
      } else if (t[i] == '(' || t[i] == '{') {
        ++depth;
      } else if ((t[i] == ')' || t[i] == '}') && depth > 0) {
        --depth;
      }
    }
    return quoted || depth > 0;
  };
  const std::string alphabet = "(){}\"\\a \n";
  std::uint64_t x = 12345;
  auto next = [&] {  // xorshift: deterministic, no <random> distribution differences
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  };
  int incomplete = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text;
    const std::size_t n = next() % 24;
    for (std::size_t i = 0; i < n; ++i) text += alphabet[next() % alphabet.size()];
    vtloc::ports::BottleTextScanner scanner;
    for (std::size_t at = 0; at < text.size();) {
      const std::size_t piece = 1 + next() % 5;
      scanner.feed(std::string_view(text).substr(at, piece));
      at += piece;
    }
    ASSERT_EQ(scanner.needs_more(), reference(text)) << "text: " << text;
    ASSERT_EQ(vtloc::ports::bottle_text_needs_more(text), reference(text)) << "text: " << text;
    incomplete += reference(text) ? 1 : 0;
  }
  EXPECT_GT(incomplete, 1000);  // both outcomes are exercised
  EXPECT_LT(incomplete, 19000);
}
